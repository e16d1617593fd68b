"""Which MuJoCo versions agree on the shipped libraries' gaits, and by how much.

python -m tools.experiments.mujoco_versions.compare tools/experiments/mujoco_versions/mujoco_*.json

For each robot and each pair of versions: identical to the last bit, or the largest absolute
difference of forward velocity (m/s), yaw rate (deg/s) and the primitive's dx, dy (m), dtheta (rad).
"""

from __future__ import annotations

import itertools
import json
import sys

import numpy as np

QUANTITIES = ("v m/s", "yaw deg/s", "dx m", "dy m", "dtheta rad")


def main(paths: list[str]) -> None:
    runs = [json.loads(open(p).read()) for p in paths]
    robots = [k for k in runs[0] if k != "mujoco" and not k.endswith("_model_hash")]
    print("| robot | versions | gaits | result |")
    print("| --- | --- | --- | --- |")
    for robot in robots:
        for a, b in itertools.combinations(runs, 2):
            x, y = np.array(a[robot]), np.array(b[robot])
            if np.array_equal(x, y):
                result = "identical to the last bit"
            else:
                worst = np.abs(x - y).max(axis=0)
                result = "max |diff| " + ", ".join(
                    f"{q} {w:.2g}" for q, w in zip(QUANTITIES, worst)
                )
            print(f"| {robot} | {a['mujoco']} vs {b['mujoco']} | {len(x)} | {result} |")


if __name__ == "__main__":
    main(sys.argv[1:])
