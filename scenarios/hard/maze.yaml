name: hard-maze
robot: snake7
library: ../../libraries/snake7_boknn.json
start:
  x: 1.0
  y: 1.0
  theta: 1.570796
goal:
  x: 5.0
  y: 5.0
  radius: 0.3
bounds:
  xmin: 0.0
  xmax: 6.0
  ymin: 0.0
  ymax: 6.0
obstacles:
- type: cylinder
  x: 2.0
  y: 0.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 0.2857
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 0.5714
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 0.8571
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 1.1429
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 1.4286
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 1.7143
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 2.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 2.2857
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 2.5714
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 2.8571
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 3.1429
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 3.4286
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 3.7143
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 4.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 2.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 2.2857
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 2.5714
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 2.8571
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 3.1429
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 3.4286
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 3.7143
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 4.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 4.2857
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 4.5714
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 4.8571
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 5.1429
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 5.4286
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 5.7143
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.0
  y: 6.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0
  y: 4.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.28
  y: 4.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.56
  y: 4.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.84
  y: 4.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 3.12
  y: 4.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 3.4
  y: 4.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.6
  y: 4.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 4.88
  y: 4.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 5.16
  y: 4.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 5.44
  y: 4.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 5.72
  y: 4.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 6.0
  y: 4.0
  radius: 0.2
  height: 0.5
planner:
  name: astar
  time_limit_s: 300
seed: 0
