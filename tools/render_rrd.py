"""Top-down PNG of a gaitplan recording, drawn from what the .rrd file holds (not from the solver).

python tools/render_rrd.py runs/goal8/astar.rrd out.png [--frame K]

A tensegrity's recording (rods and cables, `gaitplan.viz.structure`) also gets its structure at
sample K of the executed run (default: the last) drawn in the top-down view and in a 3D panel.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from gaitplan.viz.readback import read_recording  # noqa: E402


def strips(entity, key="LineStrips3D:strips"):
    for row in entity.components.get(key, []):
        for strip in row or []:
            yield np.array(strip)


class _Labels:
    """A legend label for the first artist of each kind, none for the rest."""

    def __init__(self) -> None:
        self.seen: set[str] = set()

    def __call__(self, text: str) -> str | None:
        if text in self.seen:
            return None
        self.seen.add(text)
        return text


def render(rrd: str, png: str, frame: int = -1) -> None:
    data = read_recording(rrd)
    label = _Labels()
    rods, cables = data.get("/world/robot/rods"), data.get("/world/robot/cables")
    structure = rods is not None and cables is not None
    fig = plt.figure(figsize=(15, 8) if structure else (8, 8))
    ax = fig.add_subplot(1, 2, 1) if structure else fig.add_subplot(1, 1, 1)
    if "/world/obstacles" in data:
        e = data["/world/obstacles"]
        for c, r in zip(
            e.components["Cylinders3D:centers"][0], e.components["Cylinders3D:radii"][0]
        ):
            ax.add_patch(plt.Circle(c[:2], r, color="tab:blue", alpha=0.6, label=label("obstacle")))
    for s in strips(data["/world/goal"]):
        ax.plot(s[:, 0], s[:, 1], "g-", lw=2, label=label("goal disc"))
    for s in strips(data.get("/world/bounds")):
        ax.plot(s[:, 0], s[:, 1], "-", color="0.6", label=label("bounds"))
    if "/world/tree/expected" in data:
        for s in strips(data["/world/tree/expected"]):
            ax.plot(
                s[:, 0], s[:, 1], "-", color="#9696d2", lw=0.4,
                label=label("edge as the library expects it"),
            )  # fmt: skip
    if "/world/tree/edges" in data:
        for s in strips(data["/world/tree/edges"]):
            ax.plot(
                s[:, 0], s[:, 1], "-", color="tab:orange", lw=0.7,
                label=label("tree edge (simulated)"),
            )  # fmt: skip
    nodes = data.get("/world/tree/nodes")
    if nodes:
        pts = np.array([row[0] for row in nodes.components["Points3D:positions"]])
        dots = ax.scatter(
            pts[:, 0], pts[:, 1], c=np.arange(len(pts)), cmap="viridis", s=10, zorder=3,
            label=label("expanded node"),
        )  # fmt: skip
        bar = fig.colorbar(dots, ax=ax, shrink=0.6, pad=0.02)
        bar.set_label("expansion order (node index)", fontsize=8)
    if "/world/path" in data:
        for s in strips(data["/world/path"]):
            ax.plot(
                s[:, 0],
                s[:, 1],
                "r-",
                lw=2.5,
                zorder=4,
                label=label("plan, as simulated while planning"),
            )
    if "/world/executed" in data:
        for s in strips(data["/world/executed"]):
            ax.plot(
                s[:, 0], s[:, 1], "k--", lw=1, zorder=5,
                label=label("executed in MuJoCo (reference point)"),
            )  # fmt: skip
    for name, e in data.items():
        if (
            name.startswith("/world/robot/")
            and name.count("/") == 3
            and "Transform3D:translation" in e.components
        ):
            t = np.array(e.components["Transform3D:translation"], dtype=float).reshape(-1, 3)
            ax.plot(
                t[-1, 0], t[-1, 1], "s", color="tab:red", ms=4, zorder=6,
                label=label("robot bodies at the end"),
            )  # fmt: skip
    n = nodes.rows if nodes else 0
    ax.set_title(f"{Path(rrd).name}: {n} expanded nodes (colour = expansion order)", fontsize=9)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal")
    low, high = _extent(data)
    ax.set_xlim(low, high)
    ax.set_ylim(low, high)
    ax.grid(alpha=0.3)
    if structure:
        rod_strips = [np.array(s) for s in rods.components["LineStrips3D:strips"][frame]]
        cable_strips = [np.array(s) for s in cables.components["LineStrips3D:strips"][frame]]
        for s in cable_strips:
            ax.plot(
                s[:, 0], s[:, 1], "-", color="tab:orange", lw=0.6, zorder=6, label=label("cable")
            )
        for s in rod_strips:
            ax.plot(
                s[:, 0], s[:, 1], "-", color="saddlebrown", lw=2.5, zorder=7, label=label("rod")
            )
        ax3 = fig.add_subplot(1, 2, 2, projection="3d")
        for s in cable_strips:
            ax3.plot(s[:, 0], s[:, 1], s[:, 2], "-", color="tab:orange", lw=1)
        for s in rod_strips:
            ax3.plot(s[:, 0], s[:, 1], s[:, 2], "-", color="saddlebrown", lw=5)
        points = np.concatenate(rod_strips)
        centre, half = points.mean(axis=0), 1.0
        ax3.set_xlim(centre[0] - half, centre[0] + half)
        ax3.set_ylim(centre[1] - half, centre[1] + half)
        ax3.set_zlim(0, 2 * half)
        ax3.set_box_aspect((1, 1, 1))
        t = rods.index["sim_time"][frame] / 1e9
        ax3.set_title(
            f"sample {frame} (t = {t:.2f} s): {len(rod_strips)} rods, {len(cable_strips)} cables",
            fontsize=9,
        )
        ax3.set_xlabel("x (m)")
        ax3.set_ylabel("y (m)")
        ax3.set_zlabel("z (m)")
    ax.legend(fontsize=7, loc="upper left", framealpha=0.85)
    fig.savefig(png, dpi=100, bbox_inches="tight")


def _extent(data) -> tuple[float, float]:
    """A square view around the goal, the start, the executed run and the obstacles (m)."""
    points = [np.zeros((1, 2))]
    for name in ("/world/goal", "/world/executed"):
        if name in data:
            points += [s[:, :2] for s in strips(data[name])]
    if "/world/obstacles" in data:
        points.append(
            np.array(data["/world/obstacles"].components["Cylinders3D:centers"][0])[:, :2]
        )
    xy = np.concatenate(points)
    return min(-4.0, xy.min() - 1.0), max(4.0, xy.max() + 1.0)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("rrd")
    parser.add_argument("png")
    parser.add_argument("--frame", type=int, default=-1, help="Sample of the structure drawn.")
    args = parser.parse_args()
    render(args.rrd, args.png, args.frame)
