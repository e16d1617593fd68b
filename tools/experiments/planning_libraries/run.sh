#!/usr/bin/env bash
# The planning_libraries study: each shipped library's planning score on its robot's suite,
# with and without short primitives (library schema version 4). Run from the repository root:
#   bash tools/experiments/planning_libraries/run.sh
# The short-primitive libraries are regenerated (seconds each) into $WORK, not committed; each
# score.csv lands in this folder. One job at a time (planning races a wall-clock time limit).
set -euo pipefail
HERE=tools/experiments/planning_libraries
WORK=${WORK:-/tmp/planning_libraries}
mkdir -p "$WORK"

score() {  # name library suite [robot file]
  local name=$1 lib=$2 suite=$3
  shift 3
  gaitplan library score "$lib" --suite "$suite" --out "$HERE/$name" "$@" > "$WORK/$name.log" 2>&1
  grep -o '\*\*.*\*\*' "$HERE/$name/score.md"
}

short() {  # library out [robot file]: the library with the robot file's short durations
  local lib=$1 out=$2
  shift 2
  [ -f "$out" ] || gaitplan library add-short-primitives "$lib" --out "$out" --workers 2 "$@"
}

for lib in snake7_boknn snake7_gp-elites; do
  short libraries/$lib.json "$WORK/${lib}_short.json"
  score "$lib" libraries/$lib.json scenarios/suites/snake7
  score "${lib}_short" "$WORK/${lib}_short.json" scenarios/suites/snake7
done
for lib in superball_boknn superball_gp-elites; do
  short libraries/$lib.json "$WORK/${lib}_short.json"
  score "$lib" libraries/$lib.json scenarios/suites/superball
  score "${lib}_short" "$WORK/${lib}_short.json" scenarios/suites/superball
done
short libraries/ant_boknn.json "$WORK/ant_boknn_short.json" --robot scenarios/ant/robot.yaml
score ant_boknn libraries/ant_boknn.json scenarios/suites/ant
score ant_boknn_short "$WORK/ant_boknn_short.json" scenarios/suites/ant
