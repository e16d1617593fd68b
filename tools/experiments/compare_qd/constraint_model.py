"""How well GP-Elites v2's model points at stable gaits before any gait is stable.

    python -m tools.experiments.compare_qd.constraint_model [--train 300] [--reps 4]

On the sparsity study's 20,000 uniform SUPERball gaits (`../superball_sparsity/samples.csv`,
each scored over 3 starts), fits the model GP-Elites uses — `SharedKernelGP` of velocity, yaw
rate and log yaw-rate spread over every gait, hyperparameters on the latest 100 — to `--train`
random gaits, ranks the other gaits by its P(stable), and prints, per repetition, how many
training gaits were stable and the share of stable and in-bin gaits among the top 200, next
to their share among all gaits.
"""

from __future__ import annotations

import argparse
import csv
import math
from pathlib import Path

import numpy as np

from gaitplan.learn import make_method
from gaitplan.learn.gp_elites import MAX_HYPEROPT_POINTS, MIN_SPREAD_DEG_S
from gaitplan.learn.surrogates import SharedKernelGP
from gaitplan.robots import get_robot

SAMPLES = Path(__file__).resolve().parents[1] / "superball_sparsity" / "samples.csv"
TOP = 200


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--train", type=int, default=300)
    parser.add_argument("--reps", type=int, default=4)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    spec = get_robot("superball")
    gp_elites = make_method("gp-elites", spec, None, 0)  # for its box and p_stable
    with SAMPLES.open() as f:
        rows = list(csv.DictReader(f))
    X = np.array(
        [gp_elites.box.to_unit(np.array([float(r[p]) for p in spec.param_names])) for r in rows]
    )
    Y = np.array(
        [
            [
                float(r["forward_velocity_m_s"]),
                float(r["yaw_rate_deg_s"]),
                math.log(max(float(r["yaw_rate_spread_deg_s"]), MIN_SPREAD_DEG_S)),
            ]
            for r in rows
        ]
    )
    stable = np.array([r["stable"] == "1" for r in rows])
    in_bin = np.array([r["bin"] != "" for r in rows])
    print(f"all {len(rows)} gaits: stable {stable.mean():.2%}, in a bin {in_bin.mean():.2%}")
    rng = np.random.default_rng(args.seed)
    for rep in range(args.reps):
        order = rng.permutation(len(rows))
        train, rest = order[: args.train], order[args.train :]
        kernel = SharedKernelGP.fit_kernel(
            X[train[-MAX_HYPEROPT_POINTS:]], Y[train[-MAX_HYPEROPT_POINTS:]]
        )
        mean, std = SharedKernelGP(kernel).fit(X[train], Y[train]).predict(X[rest])
        top = rest[np.argsort(-gp_elites.p_stable(mean, std), kind="stable")[:TOP]]
        print(
            f"rep {rep}: {int(stable[train].sum())} of {args.train} training gaits stable; "
            f"top {TOP} by P(stable): stable {stable[top].mean():.1%}, in a bin {in_bin[top].mean():.1%}"
        )


if __name__ == "__main__":
    main()
