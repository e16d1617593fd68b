# moderate, and both wheels of snake7's link 2 locked
name: snake-wheels-locked
start: {sigma_x_m: 0.03, sigma_y_m: 0.03, sigma_theta_rad: 0.0349}
friction_scale: [0.8, 1.25]
actuator_scale: [0.9, 1.1]
mass_scale: [0.9, 1.1]
control_noise: 0.02
pose_noise: {sigma_xy_m: 0.01, sigma_theta_rad: 0.0175}
damage: {locked_joints: [w2l, w2r]}
