# Small differences: a calibrated robot on known ground.
name: mild
start: {sigma_x_m: 0.01, sigma_y_m: 0.01, sigma_theta_rad: 0.0175}   # 1 cm, 1 deg
friction_scale: [0.9, 1.1]
actuator_scale: [0.95, 1.05]
mass_scale: [0.95, 1.05]
control_noise: 0.01          # 1 % of each actuator's control range, per physics step
pose_noise: {sigma_xy_m: 0.005, sigma_theta_rad: 0.0087}              # 5 mm, 0.5 deg
