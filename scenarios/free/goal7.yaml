name: free-goal7
robot: snake7
library: ../../libraries/snake7_boknn.json
start:
  x: 0.0
  y: 0.0
  theta: 0.0
goal:
  x: -0.0
  y: -3.0
  radius: 0.3
bounds:
  xmin: -5.0
  xmax: 5.0
  ymin: -5.0
  ymax: 5.0
obstacles: []
planner:
  name: astar
  time_limit_s: 300
seed: 0
