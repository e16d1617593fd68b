# Worn robot, unknown ground, a bump now and then.
name: severe
start: {sigma_x_m: 0.05, sigma_y_m: 0.05, sigma_theta_rad: 0.0873}   # 5 cm, 5 deg
friction_scale: [0.6, 1.5]
actuator_scale: [0.8, 1.2]
mass_scale: [0.8, 1.2]
control_noise: 0.05          # 5 % of each actuator's control range, per physics step
pose_noise: {sigma_xy_m: 0.02, sigma_theta_rad: 0.0349}               # 2 cm, 2 deg
pushes: {force_per_kg_N: 2.0, duration_s: 0.2, rate_hz: 0.1}          # 0.2 g for 0.2 s, every 10 s
