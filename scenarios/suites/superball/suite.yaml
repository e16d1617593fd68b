# SUPERball's planning suite for `gaitplan library score LIB --suite scenarios/suites/superball`:
# the ring of eight goals behind boulders (paths relative to this file).
scenarios:
- ../../superball/goal1.yaml
- ../../superball/goal2.yaml
- ../../superball/goal3.yaml
- ../../superball/goal4.yaml
- ../../superball/goal5.yaml
- ../../superball/goal6.yaml
- ../../superball/goal7.yaml
- ../../superball/goal8.yaml
