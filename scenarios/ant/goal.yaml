# Gymnasium's Ant (robot.yaml next to this file) walks round two cylinders to a goal 6 m ahead
# with its BOkNN library: `gaitplan solve scenarios/ant/goal.yaml` plans, then executes the plan
# in MuJoCo and checks the executed run reaches the goal.
name: ant-goal
robot: robot.yaml  # a robot file, relative to this scenario
library: ../../libraries/ant_boknn.json
start:
  x: 0.0
  y: 0.0
  theta: 0.0
goal:
  x: 6.0
  y: 1.5
  radius: 0.5
bounds:
  xmin: -3.0
  xmax: 10.0
  ymin: -5.0
  ymax: 6.0
obstacles:
- type: cylinder
  x: 2.5
  y: 0.0
  radius: 0.3
  height: 0.5
- type: cylinder
  x: 4.5
  y: 2.0
  radius: 0.3
  height: 0.5
planner:
  name: astar
  time_limit_s: 120
seed: 0
