# moderate's start component alone (gaitplan/plan/disturbances/moderate.yaml)
name: start
start: {sigma_x_m: 0.03, sigma_y_m: 0.03, sigma_theta_rad: 0.0349}
