#!/bin/bash
# The three SUPERball BOkNN libraries of the transfer study: one per world, same seed and budget.
#   bash tools/experiments/world_transfer/build.sh            (from the repository root)
# Seed 21 is pair boknn-t3 of tools/experiments/compare_superball (seed 0 + trial 3 * 6 + method 3),
# one of its two BOkNN trials whose first in-bin gait was in the fast family on Earth.
# Run stores go to runs/world_transfer/ (ignored); the committed raw data are the libraries and
# each build's evaluations in ask order (evaluations/ROBOT_WORLD.csv, export.py).
set -euo pipefail
out=tools/experiments/world_transfer
budget=${BUDGET:-1000}
for world in earth moon mars; do
    slot -n 2 gaitplan build-library --robot superball --method boknn --budget "$budget" --workers 2 \
        --seed 21 --world "$world" --run-dir "runs/world_transfer/boknn_$world" \
        --out "$out/libraries/superball_boknn_$world.json" --quiet
    python -m tools.experiments.world_transfer.export "runs/world_transfer/boknn_$world" \
        "$out/evaluations/superball_$world.csv"
done
