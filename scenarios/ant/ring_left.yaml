# The Ant turns left a quarter round a cylinder to a goal 5 m to its left.
# Part of the Ant's planning suite (scenarios/suites/ant); not used to tune anything.
name: ant-ring-left
robot: robot.yaml
library: ../../libraries/ant_boknn.json
start:
  x: 0.0
  y: 0.0
  theta: 0.0
goal:
  x: 0.0
  y: 5.0
  radius: 0.5
bounds:
  xmin: -7.0
  xmax: 9.0
  ymin: -7.0
  ymax: 7.0
obstacles:
- type: cylinder
  x: 0.0
  y: 2.5
  radius: 0.3
  height: 0.5
- type: cylinder
  x: 1.5
  y: 1.0
  radius: 0.3
  height: 0.5
planner:
  name: astar
  time_limit_s: 120
seed: 0
