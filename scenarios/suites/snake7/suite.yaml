# snake7's planning suite for `gaitplan library score LIB --suite scenarios/suites/snake7`:
# the ring of eight goals behind obstacles and the six hard kinds (paths relative to this file).
scenarios:
- ../../goal1.yaml
- ../../goal2.yaml
- ../../goal3.yaml
- ../../goal4.yaml
- ../../goal5.yaml
- ../../goal6.yaml
- ../../goal7.yaml
- ../../goal8.yaml
- ../../hard/corridor_uturn.yaml
- ../../hard/dense_field.yaml
- ../../hard/maze.yaml
- ../../hard/narrow_gap.yaml
- ../../hard/trap.yaml
- ../../hard/zigzag.yaml
