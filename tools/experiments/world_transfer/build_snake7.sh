#!/bin/bash
# snake7 flat vs rough: BOkNN libraries on flat Earth ground and on rough.yaml, same seed and budget,
# one worker each (so each build is a function of seed and budget alone), one slot each:
#   bash tools/experiments/world_transfer/build_snake7.sh [earth] [rough]    (from the repository root)
set -euo pipefail
out=tools/experiments/world_transfer
budget=${BUDGET:-750}
worlds=("$@")
[ ${#worlds[@]} -eq 0 ] && worlds=(earth rough)
for world in "${worlds[@]}"; do
    spec=$world
    [ "$world" = rough ] && spec=$out/rough.yaml
    slot gaitplan build-library --robot snake7 --method boknn --budget "$budget" --workers 1 \
        --seed 0 --world "$spec" --run-dir "runs/world_transfer/snake7_boknn_$world" \
        --out "$out/libraries/snake7_boknn_$world.json" --quiet
    python -m tools.experiments.world_transfer.export "runs/world_transfer/snake7_boknn_$world" \
        "$out/evaluations/snake7_$world.csv"
done
