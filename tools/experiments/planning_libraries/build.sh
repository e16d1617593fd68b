#!/usr/bin/env bash
# The 2-D behaviour-space libraries of the planning_libraries study, each with as many
# evaluations as its robot's best 1-D library (snake7 BOkNN 1500, SUPERball GP-Elites 1000,
# the Ant BOkNN 800), one worker (a build with one worker is the same on every run), the switch
# table simulated as for the shipped libraries. Run from the repository root:
#   bash tools/experiments/planning_libraries/build.sh [ROBOT...]   (snake7 superball ant)
# Each writes libraries/<robot>_2d_gp-elites.json here; the run store goes to $WORK.
# `superball-1250` then resumes SUPERball's run to 1250 evaluations (BOkNN's budget), writing
# libraries/superball_2d_gp-elites_1250.json (run it after `superball`); `superball-seeds`
# builds seeds 1 and 2 at 1250 (libraries/superball_2d_gp-elites_1250_s<seed>.json).
set -euo pipefail
HERE=tools/experiments/planning_libraries
WORK=${WORK:-/tmp/planning_libraries}
mkdir -p "$HERE/libraries" "$WORK"
declare -A BUDGET=([snake7]=1500 [superball]=1000 [ant]=800)
for robot in "${@:-snake7 superball ant superball-1250 superball-seeds}"; do
  for r in $robot; do
    if [ "$r" = superball-seeds ]; then  # two more build seeds at BOkNN's 1250 evaluations
      for seed in 1 2; do
        gaitplan build-library --robot "$HERE/robots/superball_2d.yaml" --method gp-elites \
          --budget 1250 --workers 1 --seed "$seed" --run-dir "$WORK/superball_2d_gp-elites_s$seed" \
          --out "$HERE/libraries/superball_2d_gp-elites_1250_s$seed.json" --quiet
      done
      continue
    fi
    if [ "$r" = superball-1250 ]; then
      # a resumed copy of a run writes its library into itself (code e113585 on; before, it
      # wrote over the original's, and the study's run kept that one aside by hand)
      cp -r "$WORK/superball_2d_gp-elites" "$WORK/superball_2d_gp-elites_1250"
      gaitplan build-library --resume "$WORK/superball_2d_gp-elites_1250" --budget 1250 --quiet
      cp "$WORK/superball_2d_gp-elites_1250/library.json" \
        "$HERE/libraries/superball_2d_gp-elites_1250.json"
      continue
    fi
    gaitplan build-library --robot "$HERE/robots/${r}_2d.yaml" --method gp-elites \
      --budget "${BUDGET[$r]}" --workers 1 --seed 0 --run-dir "$WORK/${r}_2d_gp-elites" \
      --out "$HERE/libraries/${r}_2d_gp-elites.json" --quiet
  done
done
