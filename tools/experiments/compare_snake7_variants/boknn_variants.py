"""BOkNN ablation: UCB weight, candidate count and cross-bin transfer.

    python -m tools.experiments.compare_snake7_variants.boknn_variants --out tools/experiments/compare_snake7_variants
    python -m tools.experiments.compare_snake7_variants.boknn_variants --robot superball --budget 500 \
        --only default,anchor-transfer-all,transfer-all --out tools/experiments/compare_superball_variants

Runs boknn with changed `BOkNNOptions` (5 trials x 250 evaluations each by default, seeds
from 100) and prints each variant's final QD score next to the default boknn of the robot's
main comparison (tools/experiments/compare_ROBOT, cut at this budget). `--report` skips the
runs and prints the scores of the committed series.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from gaitplan.compare import mean_ci, run_experiment
from gaitplan.compare.report import curves
from gaitplan.learn import BOkNNOptions
from gaitplan.robots import get_robot
from tools.experiments.comparison import read_runs


def variants(n_bins: int) -> dict[str, BOkNNOptions]:
    """The ablation's variants; "all" is a radius covering every bin of an `n_bins` robot."""
    every = n_bins - 1
    return {
        "default": BOkNNOptions(),  # the same seeds as the variants: what they differ from
        "kappa-0.3": BOkNNOptions(kappa=0.3),
        "candidates-64": BOkNNOptions(n_biased_candidates=64),
        # cross-bin transfer: node k also learns from bins k-1..k+1 or from every bin
        # (GP training data, proposal anchors, or both)
        "gp-transfer-1": BOkNNOptions(gp_transfer_bins=1),
        "anchor-transfer-1": BOkNNOptions(anchor_transfer_bins=1),
        "transfer-1": BOkNNOptions(gp_transfer_bins=1, anchor_transfer_bins=1),
        "gp-transfer-all": BOkNNOptions(gp_transfer_bins=every),  # one GP on every stable gait
        "anchor-transfer-all": BOkNNOptions(anchor_transfer_bins=every),  # steps from any bin's
        "transfer-all": BOkNNOptions(gp_transfer_bins=every, anchor_transfer_bins=every),
    }


def qd(rows, n_bins):
    ((_, v),) = curves(rows, n_bins).values()
    mean, lo, hi = mean_ci(v.sum(axis=2)[:, -1:])
    return f"{mean[0]:.2f} ± {(hi[0] - lo[0]) / 2:.2f} ({v.shape[0]} trials)"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robot", default="snake7")
    parser.add_argument(
        "--out", default=None, help="default tools/experiments/compare_ROBOT_variants"
    )
    parser.add_argument("--trials", type=int, default=5)
    parser.add_argument("--budget", type=int, default=250)
    parser.add_argument("--baseline", default=None, help="default tools/experiments/compare_ROBOT")
    parser.add_argument("--only", default="", help="comma-separated variant names (default all)")
    parser.add_argument(
        "--report", action="store_true", help="only print the scores of the committed runs"
    )
    args = parser.parse_args()
    n_bins = get_robot(args.robot).n_bins
    table = variants(n_bins)
    names = args.only.split(",") if args.only else list(table)
    unknown = [n for n in names if n not in table]
    if unknown:
        raise SystemExit(f"--only: unknown variant(s) {unknown}; expected some of {list(table)}")
    args.out = args.out or f"tools/experiments/compare_{args.robot}_variants"
    args.baseline = args.baseline or f"tools/experiments/compare_{args.robot}"
    base_rows = [  # the main comparison's boknn, cut at this ablation's budget
        r for r in read_runs([Path(args.baseline)], ["boknn"]) if r["evaluations"] <= args.budget
    ]
    print(f"boknn of {args.baseline} at {args.budget} evaluations: {qd(base_rows, n_bins)}")
    for name in names:
        out = Path(args.out) / name
        if args.report and not (out / "runs").is_dir():
            print(f"boknn {name}: not run (no {out / 'runs'})")
            continue
        if not args.report:
            run_experiment(
                args.robot, ["boknn"], args.trials, args.budget, out, 2, 100, None, table[name]
            )
        rows = read_runs([out], ["boknn"])
        print(f"boknn {name}: {qd(rows, n_bins)}", flush=True)


if __name__ == "__main__":
    main()
