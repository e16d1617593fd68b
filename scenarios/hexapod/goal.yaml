# The hexapod (robot.yaml next to this file) walks round two posts to a goal 4 m ahead with its
# BOkNN library: `gaitplan solve scenarios/hexapod/goal.yaml` plans, then executes the plan in
# MuJoCo and checks the executed run reaches the goal.
name: hexapod-goal
robot: robot.yaml  # a robot file, relative to this scenario
library: ../../libraries/hexapod_boknn.json
start:
  x: 0.0
  y: 0.0
  theta: 0.0
goal:
  x: 4.0
  y: 1.0
  radius: 0.3
bounds:
  xmin: -2.0
  xmax: 7.0
  ymin: -3.0
  ymax: 4.0
obstacles:
- type: cylinder
  x: 1.5
  y: 0.0
  radius: 0.15
  height: 0.3
- type: cylinder
  x: 3.0
  y: 1.4
  radius: 0.15
  height: 0.3
planner:
  name: astar
  time_limit_s: 120
seed: 0
