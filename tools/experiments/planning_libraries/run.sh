#!/usr/bin/env bash
# The planning_libraries study: each library's planning score on its robot's suite, with and
# without short primitives (library schema version 4): the shipped 1-D libraries, and the 2-D
# behaviour-space libraries that build.sh makes (in libraries/ here). Run from the repository
# root after build.sh:
#   bash tools/experiments/planning_libraries/run.sh [1d] [2d]     (default: both)
# The short-primitive libraries and the 2-D robots' suites are regenerated (seconds each) into
# $WORK, not committed; each score.csv lands in this folder. One job at a time (planning races
# a wall-clock time limit).
set -euo pipefail
HERE=tools/experiments/planning_libraries
WORK=${WORK:-/tmp/planning_libraries}
mkdir -p "$WORK"

score() {  # name library suite
  gaitplan library score "$2" --suite "$3" --out "$HERE/$1" > "$WORK/$1.log" 2>&1
  grep -o '\*\*.*\*\*' "$HERE/$1/score.md"
}

short() {  # library out [--robot FILE]: the library with the robot file's short durations
  local lib=$1 out=$2
  shift 2
  [ -f "$out" ] || gaitplan library add-short-primitives "$lib" --out "$out" --workers 2 "$@"
}

both() {  # name library suite [--robot FILE]: the library as it is, then with short primitives
  local name=$1 lib=$2 suite=$3
  shift 3
  short "$lib" "$WORK/${name}_short.json" "$@"
  score "$name" "$lib" "$suite"
  score "${name}_short" "$WORK/${name}_short.json" "$suite"
}

for part in "${@:-1d 2d}"; do
  for p in $part; do
    if [ "$p" = 1d ]; then
      both snake7_boknn libraries/snake7_boknn.json scenarios/suites/snake7
      # the shipped MC library, without short primitives (session 11, code 92bb104)
      score snake7_mc libraries/snake7_mc.json scenarios/suites/snake7
      # no longer shipped (it misses the trap): kept as planning_hard's data since session 11
      both snake7_gp-elites tools/experiments/planning_hard/gp_elites_library/snake7_gp-elites.json \
        scenarios/suites/snake7
      for lib in superball_boknn superball_gp-elites; do
        both "$lib" "libraries/$lib.json" scenarios/suites/superball
      done
      # the shipped MAP-Elites library, without short primitives (session 11, code 92bb104)
      score superball_map-elites libraries/superball_map-elites.json scenarios/suites/superball
      both ant_boknn libraries/ant_boknn.json scenarios/suites/ant --robot scenarios/ant/robot.yaml
    else
      for robot in snake7 superball ant; do
        file="$HERE/robots/${robot}_2d.yaml"
        python "$HERE/suite.py" "scenarios/suites/$robot" "$file" "$WORK/suite_${robot}_2d"
        both "${robot}_2d_gp-elites" "$HERE/libraries/${robot}_2d_gp-elites.json" \
          "$WORK/suite_${robot}_2d" --robot "$file"
      done
      for name in superball_2d_gp-elites_1250 superball_2d_gp-elites_1250_s1 \
        superball_2d_gp-elites_1250_s2; do
        both "$name" "$HERE/libraries/$name.json" "$WORK/suite_superball_2d" \
          --robot "$HERE/robots/superball_2d.yaml"
      done
    fi
  done
done
