#!/usr/bin/env bash
# The 2-D behaviour-space libraries of the planning_libraries study, each with as many
# evaluations as its robot's best 1-D library (snake7 BOkNN 1500, SUPERball GP-Elites 1000,
# the Ant BOkNN 800), one worker (a build with one worker is the same on every run), the switch
# table simulated as for the shipped libraries. Run from the repository root:
#   bash tools/experiments/planning_libraries/build.sh [ROBOT...]   (snake7 superball ant)
# Each writes libraries/<robot>_2d_gp-elites.json here; the run store goes to $WORK.
set -euo pipefail
HERE=tools/experiments/planning_libraries
WORK=${WORK:-/tmp/planning_libraries}
mkdir -p "$HERE/libraries" "$WORK"
declare -A BUDGET=([snake7]=1500 [superball]=1000 [ant]=800)
for robot in "${@:-snake7 superball ant}"; do
  for r in $robot; do
    gaitplan build-library --robot "$HERE/robots/${r}_2d.yaml" --method gp-elites \
      --budget "${BUDGET[$r]}" --workers 1 --seed 0 --run-dir "$WORK/${r}_2d_gp-elites" \
      --out "$HERE/libraries/${r}_2d_gp-elites.json" --quiet
  done
done
