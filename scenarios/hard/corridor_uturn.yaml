name: hard-corridor_uturn
robot: snake7
library: ../../libraries/snake7_boknn.json
start:
  x: 0.0
  y: 0.9
  theta: 0.0
goal:
  x: 0.0
  y: -0.9
  radius: 0.3
bounds:
  xmin: -2.0
  xmax: 6.0
  ymin: -1.9
  ymax: 1.9
obstacles:
- type: cylinder
  x: -2.0
  y: 0.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: -1.7105
  y: 0.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: -1.4211
  y: 0.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: -1.1316
  y: 0.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: -0.8421
  y: 0.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: -0.5526
  y: 0.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: -0.2632
  y: 0.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 0.0263
  y: 0.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 0.3158
  y: 0.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 0.6053
  y: 0.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 0.8947
  y: 0.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 1.1842
  y: 0.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 1.4737
  y: 0.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 1.7632
  y: 0.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.0526
  y: 0.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.3421
  y: 0.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.6316
  y: 0.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 2.9211
  y: 0.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 3.2105
  y: 0.0
  radius: 0.2
  height: 0.5
- type: cylinder
  x: 3.5
  y: 0.0
  radius: 0.2
  height: 0.5
planner:
  name: astar
  time_limit_s: 300
seed: 0
