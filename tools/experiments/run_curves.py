"""Every trial's own aggregate curve, one panel per method: plateaus and jumps behind a mean.

    python -m tools.experiments.run_curves DIR [--out DIR/run_curves.png]

Reads DIR's runs (DIR/runs/<method>-t<k>/best_per_bin.csv, a `gaitplan compare` output) and draws, per method, each trial's
QD score (sum over bins of its best velocity, m/s) against evaluations, with the mean over
trials in black. A mean that still rises can be every trial rising, or flat trials and a few
late jumps; this figure tells which.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from gaitplan.compare.report import curves  # noqa: E402
from tools.experiments.comparison import read_runs  # noqa: E402


def experiment_title(directory: Path) -> str:
    """The heading of the comparison's summary.md ("superball: boknn, knn; 10 trials x 3000
    evaluations"), or the directory's name when it has none."""
    summary = directory / "summary.md"
    if summary.exists():
        heading = summary.read_text().partition("\n")[0]
        if heading.startswith("# "):
            return heading[2:]
    return directory.name


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dir", type=Path, help="a `gaitplan compare` output directory")
    parser.add_argument("--out", type=Path, help="PNG path (default DIR/run_curves.png)")
    args = parser.parse_args()
    rows = read_runs([args.dir])
    n_bins = max(r["bin"] for r in rows) + 1
    data = curves(rows, n_bins)
    cols = min(3, len(data))
    n_rows = math.ceil(len(data) / cols)
    fig, axes = plt.subplots(
        n_rows, cols, figsize=(4.5 * cols, 3.2 * n_rows), squeeze=False, sharey=True
    )
    for ax in axes.flat[len(data) :]:
        ax.axis("off")
    for ax, (method, (evals, v)) in zip(axes.flat, data.items()):
        aggregate = v.sum(axis=2)
        for trial, series in enumerate(aggregate):
            ax.plot(evals, series, lw=1.0, alpha=0.7, label=f"t{trial}")
        ax.plot(evals, aggregate.mean(axis=0), color="black", lw=2.0, label="mean")
        ax.set_title(f"{method}: {aggregate.shape[0]} trials", fontsize=9)
        ax.set_xlabel("evaluations", fontsize=8)
        ax.set_ylabel("QD score (m/s)", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(alpha=0.3)
    axes.flat[0].legend(fontsize=6, ncol=2)
    fig.suptitle(
        f"{experiment_title(args.dir)}: each trial's aggregate (sum of best velocity over bins)"
    )
    fig.tight_layout()
    out = args.out or args.dir / "run_curves.png"
    fig.savefig(out, dpi=90)
    plt.close(fig)
    print(out)


if __name__ == "__main__":
    main()
