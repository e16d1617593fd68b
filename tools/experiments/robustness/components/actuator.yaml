# moderate's actuator component alone (gaitplan/plan/disturbances/moderate.yaml)
name: actuator
actuator_scale: [0.9, 1.1]
