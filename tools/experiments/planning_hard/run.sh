#!/bin/sh
# The planning_hard study: run from the repository root (see README.md).
set -e
out=tools/experiments/planning_hard
gaitplan benchmark scenarios/hard/*.yaml --control-sets libraries/snake7_boknn.json \
  --planners astar,astar-euclidean,astar-plain,rrt,kpiece --time-limit 60 --workers 2 \
  --out "$out/hard"
gaitplan benchmark scenarios/goal*.yaml scenarios/free/goal*.yaml \
  --control-sets libraries/snake7_boknn.json --planners astar,astar-euclidean \
  --time-limit 60 --workers 2 --out "$out/shipped"
rm -f "$out"/hard/runs/*.rrd "$out"/shipped/runs/*.rrd  # recordings: tens of MB, rerun to get them
