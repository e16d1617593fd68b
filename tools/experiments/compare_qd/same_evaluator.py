"""Print a robot's evaluation outcomes for fixed gaits and seeds, to compare two gaitplan versions.

    python tools/experiments/compare_qd/same_evaluator.py ROBOT LIBRARY.json > new.txt
    (cd OLD_CHECKOUT && PYTHONPATH=$PWD python .../same_evaluator.py ROBOT LIBRARY.json) > old.txt
    cmp old.txt new.txt

Evaluates 3 uniform random gaits (numpy seed 0) and every gait of LIBRARY, each with start seed
7, and prints forward velocity, yaw rate and stability with full precision. Identical output
means the two versions' evaluators agree bit for bit on these gaits, so series recorded by one
can stand beside series recorded by the other. Uses only APIs older than this study.
"""

from __future__ import annotations

import json
import sys

import numpy as np

from gaitplan.evaluate import Evaluator
from gaitplan.robots import get_robot


def main() -> None:
    spec = get_robot(sys.argv[1])
    evaluator = Evaluator(spec)
    lower, upper = np.asarray(spec.lower_bounds), np.asarray(spec.upper_bounds)
    rng = np.random.default_rng(0)
    gaits = [lower + rng.random(spec.n_params) * (upper - lower) for _ in range(3)]
    with open(sys.argv[2]) as f:
        gaits += [np.asarray(g["params"]) for g in json.load(f)["gaits"]]
    print("model_hash", spec.model_hash())
    for params in gaits:
        o = evaluator.evaluate(params, seed=7)
        print(repr(o.forward_velocity_m_s), repr(o.yaw_rate_deg_s), o.stable)


if __name__ == "__main__":
    main()
