"""BOkNN ablation on snake7: UCB weight, candidate count and cross-bin transfer.

    python tools/boknn_variants.py --out tools/results/compare-snake7-variants

Runs boknn with changed `MethodOptions` (5 trials x 250 evaluations each, like the main
comparison's budget) and prints each variant's final QD score next to the default boknn of
tools/results/compare-snake7 (10 trials).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from gaitplan.build.methods import MethodOptions
from gaitplan.compare import mean_ci, read_series, read_tidy_csv, run_experiment, write_tidy_csv
from gaitplan.compare.report import curves

VARIANTS = {
    "default": MethodOptions(),  # the same seeds as the variants: the baseline they differ from
    "kappa-0.3": MethodOptions(kappa=0.3),
    "candidates-64": MethodOptions(n_biased_candidates=64),
    # cross-bin transfer: node k also learns from bins k-1..k+1 (GP data, proposal anchors, both)
    "gp-transfer-1": MethodOptions(gp_transfer_bins=1),
    "anchor-transfer-1": MethodOptions(anchor_transfer_bins=1),
    "transfer-1": MethodOptions(gp_transfer_bins=1, anchor_transfer_bins=1),
    "gp-transfer-all": MethodOptions(gp_transfer_bins=14),  # one GP on every stable sample
}


def qd(rows, n_bins=15):
    ((_, v),) = curves(rows, n_bins).values()
    mean, lo, hi = mean_ci(v.sum(axis=2)[:, -1:])
    return f"{mean[0]:.2f} ± {(hi[0] - lo[0]) / 2:.2f} ({v.shape[0]} trials)"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="tools/results/compare-snake7-variants")
    parser.add_argument("--trials", type=int, default=5)
    parser.add_argument("--budget", type=int, default=250)
    parser.add_argument("--baseline", default="tools/results/compare-snake7")
    parser.add_argument("--only", default="", help="comma-separated variant names (default all)")
    args = parser.parse_args()
    base_rows = [  # the main comparison's boknn, cut at this ablation's budget
        r
        for r in read_tidy_csv(Path(args.baseline) / "best_per_bin.csv")
        if r["method"] == "boknn" and r["evaluations"] <= args.budget
    ]
    print(f"boknn of {args.baseline} at {args.budget} evaluations: {qd(base_rows)}")
    names = args.only.split(",") if args.only else list(VARIANTS)
    for name in names:
        options = VARIANTS[name]
        out = Path(args.out) / name
        pairs = run_experiment(
            "snake7", ["boknn"], args.trials, args.budget, out, 2, 100, None, options
        )
        rows = read_series(out, pairs)
        write_tidy_csv(rows, out / "best_per_bin.csv")
        print(f"boknn {name}: {qd(rows)}", flush=True)


if __name__ == "__main__":
    main()
