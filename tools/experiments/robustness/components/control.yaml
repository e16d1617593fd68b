# moderate's control component alone (gaitplan/plan/disturbances/moderate.yaml)
name: control
control_noise: 0.02
