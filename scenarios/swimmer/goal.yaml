# Gymnasium's Swimmer (robot.yaml next to this file) swims round a post to a goal 7 m ahead with
# its GP-Elites library: `gaitplan solve scenarios/swimmer/goal.yaml` plans, then executes the
# plan in MuJoCo. The Swimmer's geoms collide with nothing by default (contype = conaffinity =
# 0); the result's obstacle_contacts says how the post was made to collide with them.
name: swimmer-goal
robot: robot.yaml  # a robot file, relative to this scenario
library: ../../libraries/swimmer_gp-elites.json
start:
  x: 0.0
  y: 0.0
  theta: 0.0
goal:
  x: 7.0
  y: 2.0
  radius: 1.0
bounds:
  xmin: -4.0
  xmax: 12.0
  ymin: -6.0
  ymax: 8.0
obstacles:
- type: cylinder
  x: 3.5
  y: 0.3
  radius: 0.4
  height: 0.5
planner:
  name: astar
  time_limit_s: 180
seed: 0
