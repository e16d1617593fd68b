name: hard-maze
robot: snake7
library: ../../libraries/snake7_boknn.json
start:
  x: 1.25
  y: 1.0
  theta: 1.570796
goal:
  x: 6.25
  y: 5.0
  radius: 0.3
bounds:
  xmin: 0.0
  xmax: 7.5
  ymin: 0.0
  ymax: 6.0
obstacles:
- type: cylinder
  x: 2.5
  y: 0.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.5
  y: 0.28
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.5
  y: 0.56
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.5
  y: 0.84
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.5
  y: 1.12
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.5
  y: 1.4
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.5
  y: 1.68
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.5
  y: 1.96
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.5
  y: 2.24
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.5
  y: 2.52
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.5
  y: 2.8
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.5
  y: 3.08
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.5
  y: 3.36
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.5
  y: 3.64
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.5
  y: 3.92
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.5
  y: 4.2
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 5.0
  y: 1.8
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 5.0
  y: 2.08
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 5.0
  y: 2.36
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 5.0
  y: 2.64
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 5.0
  y: 2.92
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 5.0
  y: 3.2
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 5.0
  y: 3.48
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 5.0
  y: 3.76
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 5.0
  y: 4.04
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 5.0
  y: 4.32
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 5.0
  y: 4.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 5.0
  y: 4.88
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 5.0
  y: 5.16
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 5.0
  y: 5.44
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 5.0
  y: 5.72
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 5.0
  y: 6.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 5.0
  y: 3.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.72
  y: 3.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.44
  y: 3.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.16
  y: 3.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 3.88
  y: 3.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 3.6
  y: 3.6
  radius: 0.2
  height: 0.5
planner:
  name: astar
  time_limit_s: 300
seed: 0
