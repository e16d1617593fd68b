name: superball-free-goal7
robot: superball
library: ../../../libraries/superball_boknn.json
start:
  x: 0.0
  y: 0.0
  theta: 0.0
goal:
  x: -0.0
  y: -6.5
  radius: 0.5
bounds:
  xmin: -10.0
  xmax: 10.0
  ymin: -10.0
  ymax: 10.0
obstacles: []
planner:
  name: astar
  time_limit_s: 300
seed: 0
