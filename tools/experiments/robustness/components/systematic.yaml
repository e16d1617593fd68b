# moderate's systematic part: friction, actuator strength and mass scales, drawn once per run
name: systematic
friction_scale: [0.8, 1.25]
actuator_scale: [0.9, 1.1]
mass_scale: [0.9, 1.1]
