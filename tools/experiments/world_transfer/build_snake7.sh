#!/bin/bash
# snake7 flat vs rough: BOkNN libraries on flat Earth ground and on rough.yaml, same seed and budget.
#   bash tools/experiments/world_transfer/build_snake7.sh      (from the repository root)
set -euo pipefail
out=tools/experiments/world_transfer
budget=${BUDGET:-750}
for world in earth rough; do
    spec=$world
    [ "$world" = rough ] && spec=$out/rough.yaml
    slot -n 2 gaitplan build-library --robot snake7 --method boknn --budget "$budget" --workers 2 \
        --seed 0 --world "$spec" --run-dir "runs/world_transfer/snake7_boknn_$world" \
        --out "$out/libraries/snake7_boknn_$world.json" --quiet
    python -m tools.experiments.world_transfer.export "runs/world_transfer/snake7_boknn_$world" \
        "$out/evaluations/snake7_$world.csv"
done
