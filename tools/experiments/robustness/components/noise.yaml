# moderate's noise: start error, per-step control noise and pose-estimate noise
name: noise
start: {sigma_x_m: 0.03, sigma_y_m: 0.03, sigma_theta_rad: 0.0349}
control_noise: 0.02
pose_noise: {sigma_xy_m: 0.01, sigma_theta_rad: 0.0175}
