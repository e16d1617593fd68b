# moderate, and the hexapod's left middle leg removed (the IT&E damage case)
name: hexapod-leg-removed
start: {sigma_x_m: 0.03, sigma_y_m: 0.03, sigma_theta_rad: 0.0349}
friction_scale: [0.8, 1.25]
actuator_scale: [0.9, 1.1]
mass_scale: [0.9, 1.1]
control_noise: 0.02
pose_noise: {sigma_xy_m: 0.01, sigma_theta_rad: 0.0175}
damage: {removed_bodies: [lm_coxa]}
