name: hard-trap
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
  xmin: -5.0
  xmax: 6.0
  ymin: -4.0
  ymax: 4.0
obstacles:
- type: cylinder
  x: -1.5
  y: 1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: -1.2
  y: 1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: -0.9
  y: 1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: -0.6
  y: 1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: -0.3
  y: 1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 0.0
  y: 1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 0.3
  y: 1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 0.6
  y: 1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 0.9
  y: 1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 1.2
  y: 1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 1.5
  y: 1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 1.5
  y: 1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 1.5
  y: 1.3091
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 1.5
  y: 1.0182
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 1.5
  y: 0.7273
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 1.5
  y: 0.4364
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 1.5
  y: 0.1455
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 1.5
  y: -0.1455
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 1.5
  y: -0.4364
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 1.5
  y: -0.7273
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 1.5
  y: -1.0182
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 1.5
  y: -1.3091
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 1.5
  y: -1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 1.5
  y: -1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 1.2
  y: -1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 0.9
  y: -1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 0.6
  y: -1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 0.3
  y: -1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 0.0
  y: -1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: -0.3
  y: -1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: -0.6
  y: -1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: -0.9
  y: -1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: -1.2
  y: -1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: -1.5
  y: -1.6
  radius: 0.2
  height: 0.5
planner:
  name: astar
  time_limit_s: 300
seed: 0
