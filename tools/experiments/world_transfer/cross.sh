#!/bin/bash
# Cross-execution of every world's library in every world (from the repository root), one slot each:
#   bash tools/experiments/world_transfer/cross.sh [earth moon mars]
# A library is used once its build (build.sh) has written it; re-running resumes every CSV.
set -euo pipefail
out=tools/experiments/world_transfer
worlds=("$@")
[ ${#worlds[@]} -eq 0 ] && worlds=(earth moon mars)
for world in "${worlds[@]}"; do
    library=$out/libraries/superball_boknn_$world.json
    while [ ! -f "$library" ]; do sleep 20; done
    slot python -m tools.experiments.world_transfer.cross "$library" --worlds earth,moon,mars \
        --time-limit 120 --out "$out/cross_$world.csv"
done
