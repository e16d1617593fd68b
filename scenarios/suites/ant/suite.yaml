# The Ant's planning suite for `gaitplan library score LIB --suite scenarios/suites/ant`
# (a file robot: each scenario names ../../ant/robot.yaml itself).
scenarios:
- ../../ant/goal.yaml
- ../../ant/ring_left.yaml
- ../../ant/ring_right.yaml
- ../../ant/behind.yaml
- ../../ant/passage.yaml
