# The Ant's planning suite for `gaitplan library score LIB --suite scenarios/suites/ant`
# (a file robot: its scenario names ../../ant/robot.yaml itself).
scenarios:
- ../../ant/goal.yaml
