name: hard-dense_field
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
  x: 4.851
  y: 2.066
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 5.875
  y: -1.429
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 2.641
  y: 1.942
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 0.636
  y: 1.67
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 6.02
  y: -0.167
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 2.661
  y: -1.152
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 2.333
  y: -0.286
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 4.031
  y: 0.278
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 7.369
  y: 1.522
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 2.064
  y: -1.767
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 4.765
  y: -2.372
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 3.77
  y: 2.169
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 4.879
  y: 0.073
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 3.979
  y: -1.313
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 0.68
  y: -1.6
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 3.113
  y: -2.581
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 4.95
  y: 1.257
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 1.222
  y: 0.214
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 3.057
  y: 0.511
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 1.003
  y: -0.584
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 5.2
  y: -1.816
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 7.181
  y: -1.482
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 5.168
  y: -1.038
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 6.544
  y: 0.844
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 1.495
  y: 1.794
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 4.474
  y: -0.643
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 6.535
  y: -0.81
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 5.804
  y: 2.128
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 1.82
  y: -0.8
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 7.074
  y: -0.289
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 6.313
  y: -2.015
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 0.806
  y: -2.495
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 1.729
  y: 0.925
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 6.467
  y: 1.545
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 1.698
  y: -2.461
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 5.765
  y: 1.34
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 3.172
  y: -0.417
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 1.224
  y: 2.537
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 3.819
  y: -2.431
  radius: 0.15
  height: 0.5
- type: cylinder
  x: 3.29
  y: 1.512
  radius: 0.15
  height: 0.5
planner:
  name: astar
  time_limit_s: 300
seed: 0
