# What a real robot differs by: the robustness issue's acceptance level.
name: moderate
start: {sigma_x_m: 0.03, sigma_y_m: 0.03, sigma_theta_rad: 0.0349}   # 3 cm, 2 deg
friction_scale: [0.8, 1.25]
actuator_scale: [0.9, 1.1]
mass_scale: [0.9, 1.1]
control_noise: 0.02          # 2 % of each actuator's control range, per physics step
pose_noise: {sigma_xy_m: 0.01, sigma_theta_rad: 0.0175}               # 1 cm, 1 deg
