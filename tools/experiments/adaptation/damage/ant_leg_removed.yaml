# moderate, and the Ant's front left leg removed
name: ant-leg-removed
start: {sigma_x_m: 0.03, sigma_y_m: 0.03, sigma_theta_rad: 0.0349}
friction_scale: [0.8, 1.25]
actuator_scale: [0.9, 1.1]
mass_scale: [0.9, 1.1]
control_noise: 0.02
pose_noise: {sigma_xy_m: 0.01, sigma_theta_rad: 0.0175}
damage: {removed_bodies: [front_left_leg]}
