name: free-goal2
robot: snake7
library: ../../libraries/snake7_boknn.json
start:
  x: 0.0
  y: 0.0
  theta: 0.0
goal:
  x: 2.1213
  y: 2.1213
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
