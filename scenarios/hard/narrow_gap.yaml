name: hard-narrow_gap
robot: snake7
library: ../../libraries/snake7_boknn.json
start:
  x: 0.0
  y: 0.0
  theta: 0.0
goal:
  x: 4.0
  y: 0.0
  radius: 0.3
bounds:
  xmin: -1.0
  xmax: 6.0
  ymin: -3.0
  ymax: 3.0
obstacles:
- type: cylinder
  x: 2.0
  y: -3.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: -2.7143
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: -2.4286
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: -2.1429
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: -1.8571
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: -1.5714
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: -1.2857
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: -1.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: -0.7143
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: -0.4286
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: -0.1429
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 0.1429
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 0.4286
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 0.7143
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 1.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 2.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 2.25
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 2.5
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 2.75
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 3.0
  radius: 0.2
  height: 0.5
planner:
  name: astar
  time_limit_s: 300
seed: 0
