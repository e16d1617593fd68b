"""snake7's per-bin speed on flat ground and on rough.yaml, side by side.

    python -m tools.experiments.world_transfer.plot_snake7 tools/experiments/world_transfer

Reads the rough library `libraries/snake7_boknn_rough.json` and the shipped flat one
`libraries/snake7_boknn.json` (repository root), writes `snake7_bins.png` and prints the per-bin
table and summaries (markdown) the README quotes.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from gaitplan.library import load_library  # noqa: E402
from gaitplan.robots import get_robot  # noqa: E402


def main(study: Path) -> None:
    spec = get_robot("snake7")
    libraries = {
        "flat (shipped, 1,500 evaluations)": load_library("libraries/snake7_boknn.json", spec),
        "rough (750 evaluations)": load_library(
            study / "libraries" / "snake7_boknn_rough.json", spec
        ),
    }
    edges = next(iter(libraries.values())).bin_edges_deg_s
    n_bins = len(edges) - 1
    labels = [f"[{edges[b]:g}, {edges[b + 1]:g})" for b in range(n_bins)]
    fig, axes = plt.subplots(1, 2, figsize=(16, 4.8))
    panels = [("forward velocity (m/s)", lambda g: g.forward_velocity_m_s),
              ("frequency nu (Hz)", lambda g: g.params[spec.param_names.index("nu")])]  # fmt: skip
    for ax, (title, value) in zip(axes, panels):
        for k, (name, lib) in enumerate(libraries.items()):
            by_bin = {g.bin: value(g) for g in lib.gaits}
            ax.bar(np.arange(n_bins) + (k - 0.5) * 0.4, [by_bin.get(b, np.nan) for b in range(n_bins)],
                   0.4, label=f"{name}: {len(lib.gaits)}/{n_bins} bins")  # fmt: skip
        ax.set_xticks(range(n_bins), labels, rotation=45, ha="right", fontsize=8)
        ax.set_xlabel("yaw-rate bin (deg/s)")
        ax.set_title(title)
        ax.grid(axis="y", alpha=0.3)
    axes[0].legend()
    fig.suptitle("snake7 BOkNN libraries (seed 0): flat ground vs rough.yaml (±1 cm, 0.4 m)")
    fig.tight_layout()
    fig.savefig(study / "snake7_bins.png", dpi=100)
    print("| library | bins | v min / mean / max (m/s) | QD score (m/s) | mean nu (Hz) |")
    print("|---|---|---|---|---|")
    for name, lib in libraries.items():
        v = np.array([g.forward_velocity_m_s for g in lib.gaits])
        nu = np.mean([g.params[spec.param_names.index("nu")] for g in lib.gaits])
        print(f"| {name} | {len(lib.gaits)} / {n_bins} | {v.min():.3f} / {v.mean():.3f} / "
              f"{v.max():.3f} | {v.sum():.2f} | {nu:.3f} |")  # fmt: skip


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("study", type=Path)
    main(parser.parse_args().study)
