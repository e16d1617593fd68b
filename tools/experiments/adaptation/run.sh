#!/usr/bin/env bash
# The adaptation study: every command that made this folder's data (run from the repository root).
# A re-run resumes from cells/ and rewrites results.csv, table.md and success.png. The
# closed-loop cells were made with one worker (a decision's physics checks get the machine's
# two cores) on an otherwise idle machine, at code 493be05; the open-loop cells at eee102e and
# 19d3277 (the hexapod's at 7f3c3c4; open-loop execution has not changed since eee102e).
set -euo pipefail
D=tools/experiments/adaptation
GENERIC=moderate,$D/damage/friction_half.yaml,$D/damage/mars.yaml  # any robot: undamaged, slippery, Mars
gaitplan robustness scenarios/goal1.yaml \
  --executors open-loop,replan --adapt none,per-gait,gp,sysid \
  --disturb $GENERIC,$D/damage/snake_j3_dead.yaml,$D/damage/snake_wheels_locked.yaml \
  --draws 20 --clearance 0.1 --workers 1 --out $D/snake7
gaitplan robustness scenarios/ant/goal.yaml \
  --executors open-loop,replan --adapt none,per-gait,gp,sysid \
  --disturb $GENERIC,$D/damage/ant_leg_removed.yaml \
  --draws 20 --clearance 0.3 --workers 1 --out $D/ant
# the hexapod without its left middle leg (the IT&E damage case), planned 0.2 m clear (its legs
# sweep wide of the posts; planned 0.1 m clear, hexapod_0.1m/ below); also with the GP over
# the library's gaits plus 24 of the builder's archive beside it
gaitplan robustness scenarios/hexapod/goal.yaml \
  --executors open-loop,replan --adapt none,per-gait,gp,gp+archive,sysid \
  --disturb $GENERIC,$D/damage/hexapod_leg_removed.yaml \
  --draws 20 --clearance 0.2 --workers 1 --out $D/hexapod
# the hexapod undamaged, planned 0.1 m clear as in earlier rounds
gaitplan robustness scenarios/hexapod/goal.yaml \
  --executors replan --disturb moderate \
  --draws 20 --clearance 0.1 --workers 1 --out $D/hexapod_0.1m
