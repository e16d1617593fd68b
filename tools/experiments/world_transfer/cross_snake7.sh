#!/bin/bash
# snake7 flat vs rough cross-execution over the eight snake7 goals (scenarios/goal1..8.yaml), one slot:
#   bash tools/experiments/world_transfer/cross_snake7.sh      (from the repository root)
# Libraries: the rough one of build_snake7.sh and, for flat ground, the shipped
# libraries/snake7_boknn.json (BOkNN, seed 0, but budget 1,500 on 2 workers: the flat build of
# build_snake7.sh did not get CPU this session). Re-running resumes every CSV.
set -euo pipefail
out=tools/experiments/world_transfer
goals=$(printf 'scenarios/goal%d.yaml,' 1 2 3 4 5 6 7 8)
for library in $out/libraries/snake7_boknn_rough.json libraries/snake7_boknn.json; do
    name=$(basename "$library" .json)
    slot python -m tools.experiments.world_transfer.cross "$library" --worlds "earth,$out/rough.yaml" \
        --goals "${goals%,}" --time-limit 60 --out "$out/cross_$name.csv"
done
