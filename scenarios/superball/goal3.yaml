name: superball-goal3
robot: superball
library: ../../libraries/superball_boknn.json
start:
  x: 0.0
  y: 0.0
  theta: 0.0
goal:
  x: 0.0
  y: 6.5
  radius: 0.5
bounds:
  xmin: -10.0
  xmax: 10.0
  ymin: -10.0
  ymax: 10.0
obstacles:
- type: cylinder
  x: 4.0
  y: 0.0
  radius: 0.4
  height: 0.8
- type: cylinder
  x: 2.8284
  y: 2.8284
  radius: 0.4
  height: 0.8
- type: cylinder
  x: 0.0
  y: 4.0
  radius: 0.4
  height: 0.8
- type: cylinder
  x: -2.8284
  y: 2.8284
  radius: 0.4
  height: 0.8
- type: cylinder
  x: -4.0
  y: 0.0
  radius: 0.4
  height: 0.8
- type: cylinder
  x: -2.8284
  y: -2.8284
  radius: 0.4
  height: 0.8
- type: cylinder
  x: -0.0
  y: -4.0
  radius: 0.4
  height: 0.8
- type: cylinder
  x: 2.8284
  y: -2.8284
  radius: 0.4
  height: 0.8
planner:
  name: astar
  time_limit_s: 300
seed: 0
