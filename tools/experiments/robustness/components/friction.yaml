# moderate's friction component alone (gaitplan/plan/disturbances/moderate.yaml)
name: friction
friction_scale: [0.8, 1.25]
