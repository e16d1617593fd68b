#!/usr/bin/env bash
# The robustness study: every command that made this folder's data (run from the repository root).
# Each `gaitplan robustness` resumes from its cells/ when re-run, and then rewrites results.csv,
# table.md and success.png from them without simulating anything again. One worker: a
# `replan` decision simulates its candidate gaits on two threads, the machine's two cores, and
# its budget is wall-clock time (every `replan` cell: code 493be05 but components/, 92bb104;
# every `policy` cell: 19d3277).
set -euo pipefail
D=tools/experiments/robustness
# snake7: the 8 ring goals and the 6 hard scenes, planned 0.1 m clear of the cylinders
gaitplan robustness scenarios/goal?.yaml scenarios/hard/*.yaml \
  --executors open-loop,replan --disturb none,mild,moderate --draws 20 --clearance 0.1 \
  --workers 1 --out $D/snake7
# ... and the lattice policy
gaitplan robustness scenarios/goal?.yaml scenarios/hard/*.yaml \
  --executors policy --disturb none,moderate --draws 20 --clearance 0.1 \
  --workers 1 --out $D/snake7_policy
# the Ant: its legs reach 0.8 m from the torso, planned 0.3 m clear
gaitplan robustness scenarios/ant/goal.yaml \
  --executors open-loop,replan,policy --disturb none,moderate --draws 20 --clearance 0.3 \
  --workers 1 --out $D/ant
# SUPERball: its 8 goals, planned 0.1 m clear
gaitplan robustness scenarios/superball/goal?.yaml \
  --executors open-loop,replan,policy --disturb none,moderate --draws 20 --clearance 0.1 \
  --workers 1 --out $D/superball
# the mild preset for open-loop and replan on the Ant and SUPERball (code 325f4be), in
# folders of their own so that each folder's table holds all of its cells
gaitplan robustness scenarios/ant/goal.yaml \
  --executors open-loop,replan --disturb mild --draws 20 --clearance 0.3 \
  --workers 1 --out $D/ant_mild
gaitplan robustness scenarios/superball/goal2.yaml scenarios/superball/goal8.yaml \
  --executors open-loop,replan --disturb mild --draws 20 --clearance 0.1 \
  --workers 1 --out $D/superball_mild
# which part of moderate makes replan miss: its systematic part (friction, actuators, mass),
# its noise (start, control, pose estimate) and its pose-estimate noise alone (components/)
gaitplan robustness scenarios/goal8.yaml scenarios/hard/*.yaml \
  --executors replan --disturb $D/components/systematic.yaml,$D/components/noise.yaml,$D/components/pose.yaml \
  --draws 20 --clearance 0.1 --workers 1 --out $D/components
