# moderate's mass component alone (gaitplan/plan/disturbances/moderate.yaml)
name: mass
mass_scale: [0.9, 1.1]
