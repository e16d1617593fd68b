#!/bin/sh
# The planning_hard study: run from the repository root (see README.md). Three benchmarks:
#   hard/            informed A* (grid heuristic, pair expectations) on the hard suite
#   hard_baselines/  today's informed A*, astar-plain, rrt, kpiece on the hard suite
#   shipped/         informed A* and today's on the 16 shipped goals
# Pass one or more of hard, hard_baselines, shipped to run only those (default: all three);
# WORKERS=N sets the benchmark's worker processes (default 2).
set -e
out=tools/experiments/planning_hard
lib=libraries/snake7_boknn.json
parts=${*:-hard hard_baselines shipped}
for part in $parts; do
  case $part in
    hard) scenarios="scenarios/hard/*.yaml"; planners=astar ;;
    hard_baselines) scenarios="scenarios/hard/*.yaml"; planners=astar-euclidean-steady,astar-plain,rrt,kpiece ;;
    shipped) scenarios="scenarios/goal*.yaml scenarios/free/goal*.yaml"; planners=astar,astar-euclidean-steady ;;
    *) echo "run.sh: unknown part $part; expected hard, hard_baselines or shipped" >&2; exit 1 ;;
  esac
  # shellcheck disable=SC2086
  gaitplan benchmark $scenarios --control-sets "$lib" --planners "$planners" --time-limit 60 \
    --workers "${WORKERS:-2}" --out "$out/$part"
  rm -f "$out/$part"/runs/*.rrd  # recordings: tens of MB, rerun to get them
done
