#!/bin/bash
# snake7 flat vs rough cross-execution over the eight snake7 goals (scenarios/goal1..8.yaml), one slot:
#   bash tools/experiments/world_transfer/cross_snake7.sh      (from the repository root)
# A library is used once build_snake7.sh has written it; re-running resumes every CSV.
set -euo pipefail
out=tools/experiments/world_transfer
goals=$(printf 'scenarios/goal%d.yaml,' 1 2 3 4 5 6 7 8)
for world in earth rough; do
    library=$out/libraries/snake7_boknn_$world.json
    while [ ! -f "$library" ]; do sleep 20; done
    slot python -m tools.experiments.world_transfer.cross "$library" --worlds "earth,$out/rough.yaml" \
        --goals "${goals%,}" --time-limit 60 --out "$out/cross_snake7_$world.csv"
done
