# moderate's pose component alone (gaitplan/plan/disturbances/moderate.yaml)
name: pose
pose_noise: {sigma_xy_m: 0.01, sigma_theta_rad: 0.0175}
