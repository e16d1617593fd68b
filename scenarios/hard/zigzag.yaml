name: hard-zigzag
robot: snake7
library: ../../libraries/snake7_boknn.json
start:
  x: 0.0
  y: 0.0
  theta: 0.0
goal:
  x: 8.0
  y: 0.0
  radius: 0.3
bounds:
  xmin: -1.0
  xmax: 9.0
  ymin: -3.0
  ymax: 3.0
obstacles:
- type: cylinder
  x: 2.0
  y: -3.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: -2.72
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: -2.44
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: -2.16
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: -1.88
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: -1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: -1.32
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: -1.04
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: -0.76
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: -0.48
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: -0.2
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 0.08
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 0.36
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 0.64
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 0.92
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 1.2
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 3.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 2.72
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 2.44
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 2.16
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 1.88
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 1.32
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 1.04
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 0.76
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 0.48
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 0.2
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: -0.08
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: -0.36
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: -0.64
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: -0.92
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: -1.2
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 6.0
  y: -3.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 6.0
  y: -2.72
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 6.0
  y: -2.44
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 6.0
  y: -2.16
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 6.0
  y: -1.88
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 6.0
  y: -1.6
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 6.0
  y: -1.32
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 6.0
  y: -1.04
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 6.0
  y: -0.76
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 6.0
  y: -0.48
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 6.0
  y: -0.2
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 6.0
  y: 0.08
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 6.0
  y: 0.36
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 6.0
  y: 0.64
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 6.0
  y: 0.92
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 6.0
  y: 1.2
  radius: 0.2
  height: 0.5
planner:
  name: astar
  time_limit_s: 300
seed: 0
