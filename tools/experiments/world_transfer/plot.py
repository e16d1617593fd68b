"""Per-bin speed, frequency and centre-cable amplitude of the world libraries, side by side,
and what every evaluation of each build measured.

    python -m tools.experiments.world_transfer.plot tools/experiments/world_transfer

Reads `libraries/superball_boknn_{earth,moon,mars}.json` and `evaluations/superball_{world}.csv`
(what is there), writes `bins.png` (top: the libraries' gaits per bin; bottom: the yaw-rate
spread of all evaluations against the robot's 5 deg/s stability limit, the median speed per
frequency band, and the QD score over the build) and prints the tables the README quotes.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from gaitplan.library import load_library  # noqa: E402
from gaitplan.robots import get_robot  # noqa: E402

WORLDS = ("earth", "moon", "mars")
SPARSITY = "tools/experiments/superball_sparsity/samples.csv"  # Earth, 20,000 uniform samples
COLOURS = {"earth": "tab:blue", "moon": "0.5", "mars": "tab:red"}


def main(study: Path) -> None:
    spec = get_robot("superball")
    libraries = {}
    for world in WORLDS:
        path = study / "libraries" / f"superball_boknn_{world}.json"
        if path.exists():
            libraries[world] = load_library(path, spec)
    if not libraries:
        raise SystemExit(f"{study}/libraries: no superball_boknn_WORLD.json")
    edges = next(iter(libraries.values())).bin_edges_deg_s
    n_bins = len(edges) - 1
    labels = [f"[{edges[b]:g}, {edges[b + 1]:g})" for b in range(n_bins)]
    names = spec.param_names
    panels = [
        ("forward velocity (m/s)", lambda g: g.forward_velocity_m_s),
        ("ring frequency nu (Hz)", lambda g: g.params[names.index("nu")]),
        ("centre amplitude A_C (m)", lambda g: g.params[names.index("A_C")]),
    ]
    fig, grid = plt.subplots(2, 3, figsize=(18, 9.5))
    axes = grid.ravel()
    width = 0.8 / len(libraries)
    for ax, (title, value) in zip(axes, panels):
        for k, (world, lib) in enumerate(libraries.items()):
            by_bin = {g.bin: value(g) for g in lib.gaits}
            heights = [by_bin.get(b, np.nan) for b in range(n_bins)]
            ax.bar(np.arange(n_bins) + (k - (len(libraries) - 1) / 2) * width, heights, width,
                   color=COLOURS[world],
                   label=f"{world} ({lib.learned_in.gravity_m_s2:g} m/s², {len(lib.gaits)}/{n_bins} bins)")  # fmt: skip
        ax.set_xticks(range(n_bins), labels, rotation=45, ha="right", fontsize=8)
        ax.set_xlabel("yaw-rate bin (deg/s)")
        ax.set_title(title)
        ax.grid(axis="y", alpha=0.3)
    axes[0].legend()
    evaluations = {
        world: pd.read_csv(study / "evaluations" / f"superball_{world}.csv")
        for world in libraries
        if (study / "evaluations" / f"superball_{world}.csv").exists()
    }
    limit = spec.stability.max_yaw_rate_deviation_deg_s
    bands = np.array([0.1, 0.25, 0.4, 0.55, 0.7, 0.85, 1.0])
    # before a build's first in-bin gait BOkNN samples uniformly: compare worlds on those only
    firsts = [f["eval_index"][f["bin"].notna()].min() for f in evaluations.values()]
    uniform = int(min((x for x in firsts if not np.isnan(x)), default=1000))
    for world, frame in evaluations.items():
        spread = np.sort(frame["yaw_rate_spread_deg_s"].to_numpy())
        axes[3].plot(spread, np.arange(1, len(spread) + 1) / len(spread), color=COLOURS[world],
                     label=f"{world}: {np.mean(spread <= limit):.1%} within {limit:g}")  # fmt: skip
        early = frame[frame["eval_index"] < uniform]
        band = np.digitize(early["nu"], bands) - 1
        medians = [early["forward_velocity_m_s"][band == b].median() for b in range(len(bands) - 1)]
        axes[4].plot((bands[:-1] + bands[1:]) / 2, medians, "o-", color=COLOURS[world], label=world)
        axes[5].plot(frame["eval_index"] + 1, qd_curve(frame, n_bins), color=COLOURS[world],
                     label=world)  # fmt: skip
    axes[3].axvline(limit, color="k", lw=0.8, ls="--")
    axes[3].set_xscale("log")
    axes[3].set(xlabel="yaw-rate spread (deg/s, log)", ylabel="share of evaluations",
                title="stability test: yaw-rate spread of every evaluation")  # fmt: skip
    axes[4].set(xlabel="ring frequency nu (Hz)", ylabel="median forward velocity (m/s)",
                title=f"uniform samples (first {uniform} evaluations): speed by frequency")  # fmt: skip
    axes[5].set(xlabel="evaluations", title="QD score (sum of per-bin best stable, m/s)")
    for ax in axes[3:]:
        ax.grid(alpha=0.3)
        ax.legend()
    fig.suptitle(
        "SUPERball BOkNN libraries (seed 21, 1,000 evaluations) learned on Earth, Mars, Moon"
    )
    fig.tight_layout()
    fig.savefig(study / "bins.png", dpi=100)
    print(
        "| world | bin (deg/s) | v (m/s) | yaw (deg/s) | nu (Hz) | dphi (rad) | A_L | A_C | A_R |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for world, lib in libraries.items():
        for g in lib.gaits:
            p = dict(zip(names, g.params))
            print(f"| {world} | {labels[g.bin]} | {g.forward_velocity_m_s:.3f} | "
                  f"{g.yaw_rate_deg_s:.2f} | {p['nu']:.3f} | {p['dphi']:.2f} | {p['A_L']:.3f} | "
                  f"{p['A_C']:.3f} | {p['A_R']:.3f} |")  # fmt: skip
    print()
    print(
        "| world | gravity (m/s²) | bins | v min / mean / max (m/s) | QD score (m/s) | mean nu (Hz) | build wall (s) |"
    )
    print("|---|---|---|---|---|---|---|")
    for world, lib in libraries.items():
        if not lib.gaits:
            print(f"| {world} | {lib.learned_in.gravity_m_s2:g} | 0 / {n_bins} | - | 0 | - | "
                  f"{lib.provenance.wall_time_s:.0f} |")  # fmt: skip
            continue
        v = np.array([g.forward_velocity_m_s for g in lib.gaits])
        nu = np.mean([g.params[names.index("nu")] for g in lib.gaits])
        print(f"| {world} | {lib.learned_in.gravity_m_s2:g} | {len(lib.gaits)} / {n_bins} | "
              f"{v.min():.3f} / {v.mean():.3f} / {v.max():.3f} | {v.sum():.2f} | {nu:.3f} | "
              f"{lib.provenance.wall_time_s:.0f} |")  # fmt: skip
    print()
    print("| world | evaluations | stable | in a bin | yaw spread p10 / median (deg/s) | "
          f"within the spread limit (of the first {uniform}) | v ≥ 0.1 m/s |")  # fmt: skip
    print("|---|---|---|---|---|---|---|")
    for world, frame in evaluations.items():
        s = frame["yaw_rate_spread_deg_s"]
        print(f"| {world} | {len(frame)} | {int(frame['stable'].sum())} | {int(frame['bin'].notna().sum())} | "
              f"{s.quantile(0.1):.1f} / {s.median():.1f} | {int((s <= limit).sum())} "
              f"({int((s[frame['eval_index'] < uniform] <= limit).sum())}) | "
              f"{int((frame['forward_velocity_m_s'] >= spec.stability.min_forward_velocity_m_s).sum())} |")  # fmt: skip
    print()
    print(
        f"Median forward velocity (m/s) of the first {uniform} evaluations (uniform samples, before"
    )
    print("any build's first in-bin gait) by ring frequency band (count):")
    print()
    print("| world | " + " | ".join(f"nu [{a:g}, {b:g})" for a, b in zip(bands, bands[1:])) + " |")
    print("|---|" + "---|" * (len(bands) - 1))
    for world, frame in evaluations.items():
        early = frame[frame["eval_index"] < uniform]
        band = np.digitize(early["nu"], bands) - 1
        cells = [f"{early['forward_velocity_m_s'][band == b].median():.3f} ({int((band == b).sum())})"
                 for b in range(len(bands) - 1)]  # fmt: skip
        print(f"| {world} | " + " | ".join(cells) + " |")
    print()
    print("Per 1,000 samples, how many a looser yaw-spread limit would pass (speed >= the robot's")
    print(
        "minimum, yaw rate inside the bins; the robot's own test also checks every start's speed)."
    )
    print("Earth's build is BOkNN-biased after its first in-bin gait; the uniform reference for")
    print(
        f"Earth is {SPARSITY} (same model, 20,000 uniform samples); Moon's and Mars' builds never"
    )
    print("found an in-bin gait, so their 1,000 asks stayed uniform (identical in both):")
    print()
    limits = (limit, 2 * limit, 4 * limit)
    print("| samples | n | " + " | ".join(f"spread <= {x:g} deg/s" for x in limits) + " |")
    print("|---|---|" + "---|" * len(limits))
    reference = pd.read_csv(SPARSITY)
    for name, frame in [("earth uniform (sparsity study)", reference)] + [
        (f"{w} build", f) for w, f in evaluations.items()
    ]:
        fast = frame["forward_velocity_m_s"] >= spec.stability.min_forward_velocity_m_s
        in_bins = frame["yaw_rate_deg_s"].map(lambda y: spec.bin_of(y) is not None)
        spread = frame["yaw_rate_spread_deg_s"]
        per_1000 = [1000 * float((fast & in_bins & (spread <= x)).mean()) for x in limits]
        print(f"| {name} | {len(frame)} | " + " | ".join(f"{c:.1f}" for c in per_1000) + " |")


def qd_curve(frame: pd.DataFrame, n_bins: int) -> np.ndarray:
    """Sum over bins of the best stable in-bin speed so far, after each evaluation (ask order)."""
    best = np.zeros(n_bins)
    out = np.empty(len(frame))
    for i, (stable, b, v) in enumerate(
        zip(frame["stable"], frame["bin"], frame["forward_velocity_m_s"])
    ):
        if stable and not np.isnan(b):
            best[int(b)] = max(best[int(b)], v)
        out[i] = best.sum()
    return out


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("study", type=Path)
    main(parser.parse_args().study)
