"""The figures the sparsity README quotes beyond summary.md, from a study's samples.csv.

    python -m tools.experiments.superball_sparsity.sparsity_details tools/experiments/superball_sparsity/samples.csv

Over the robustly stable samples (all 3 starts): how many barely use the ring (A_C < 0.06 m),
how many turn left (+yaw), the same among those whose right triangle pumps harder than the
left, and how many have every start at 1.0 m/s or faster (the thesis' threshold read as m/s);
how many samples are stable from start 0 alone (the thesis' protocol), and how many robustly
stable samples fall off scatter.png's yaw-rate range.
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

import numpy as np

PLOT_LIMIT_DEG_S = 15.0  # scatter.png shows the bins' +-10 deg/s plus a quarter each side


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("samples", type=Path)
    args = parser.parse_args()
    with args.samples.open() as f:
        everything = list(csv.DictReader(f))
    rows = [r for r in everything if r["stable"] == "1"]
    single = sum(r["start0_stable"] == "1" for r in everything)
    print(f"start 0 alone: stable {single} of {len(everything)} ({single / len(everything):.1%})")
    col = {k: np.array([float(r[k]) for r in rows]) for k in ("A_L", "A_C", "A_R")}
    yaw = np.array([float(r["yaw_rate_deg_s"]) for r in rows])
    slowest = np.array([float(r["start_velocity_min_m_s"]) for r in rows])
    in_bin = np.array([r["bin"] != "" for r in rows])
    right = col["A_R"] > col["A_L"]
    n = len(rows)
    print(f"robustly stable: {n} ({in_bin.sum()} in a bin, {n - in_bin.sum()} beyond the bins)")
    print(f"barely use the ring (A_C < 0.06 m): {(col['A_C'] < 0.06).mean():.1%}")
    print(f"turn left (+yaw): {(yaw > 0).mean():.1%}")
    print(
        f"right triangle pumps harder: {right.sum()}, of which turn left {(yaw[right] > 0).mean():.1%}"
    )
    print(f"every start at 1.0 m/s or faster: {(slowest >= 1.0).sum()}")
    print(
        f"robustly stable off scatter.png's x range (yaw rate beyond +-{PLOT_LIMIT_DEG_S:g} deg/s): "
        f"{(yaw > PLOT_LIMIT_DEG_S).sum()} above, {(yaw < -PLOT_LIMIT_DEG_S).sum()} below"
    )


if __name__ == "__main__":
    main()
