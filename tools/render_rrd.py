"""Top-down PNG of a gaitplan recording, drawn from what the .rrd file holds (not from the solver).

python tools/render_rrd.py runs/goal8/astar.rrd out.png
"""

from __future__ import annotations

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from gaitplan.viz.readback import read_recording  # noqa: E402


def strips(entity, key="LineStrips3D:strips"):
    for row in entity.components.get(key, []):
        for strip in row or []:
            yield np.array(strip)


def render(rrd: str, png: str) -> None:
    data = read_recording(rrd)
    fig, ax = plt.subplots(figsize=(8, 8))
    if "/world/obstacles" in data:
        e = data["/world/obstacles"]
        for c, r in zip(
            e.components["Cylinders3D:centers"][0], e.components["Cylinders3D:radii"][0]
        ):
            ax.add_patch(plt.Circle(c[:2], r, color="tab:blue", alpha=0.6))
    for s in strips(data["/world/goal"]):
        ax.plot(s[:, 0], s[:, 1], "g-", lw=2)
    for s in strips(data.get("/world/bounds")):
        ax.plot(s[:, 0], s[:, 1], "-", color="0.6")
    if "/world/tree/expected" in data:
        for s in strips(data["/world/tree/expected"]):
            ax.plot(s[:, 0], s[:, 1], "-", color="#9696d2", lw=0.4)
    if "/world/tree/edges" in data:
        for s in strips(data["/world/tree/edges"]):
            ax.plot(s[:, 0], s[:, 1], "-", color="tab:orange", lw=0.7)
    nodes = data.get("/world/tree/nodes")
    if nodes:
        pts = np.array([row[0] for row in nodes.components["Points3D:positions"]])
        ax.scatter(pts[:, 0], pts[:, 1], c=np.arange(len(pts)), cmap="viridis", s=10, zorder=3)
    if "/world/path" in data:
        for s in strips(data["/world/path"]):
            ax.plot(s[:, 0], s[:, 1], "r-", lw=2.5, zorder=4)
    if "/world/executed" in data:
        for s in strips(data["/world/executed"]):
            ax.plot(s[:, 0], s[:, 1], "k--", lw=1, zorder=5)
    for name, e in data.items():
        if (
            name.startswith("/world/robot/")
            and name.count("/") == 3
            and "Transform3D:translation" in e.components
        ):
            t = np.array(e.components["Transform3D:translation"], dtype=float).reshape(-1, 3)
            ax.plot(t[-1, 0], t[-1, 1], "s", color="tab:red", ms=4, zorder=6)
    n = nodes.rows if nodes else 0
    ax.set_title(f"{rrd}: {n} expanded nodes (colour = expansion order)")
    ax.set_aspect("equal")
    ax.set_xlim(-4, 4)
    ax.set_ylim(-4, 4)
    ax.grid(alpha=0.3)
    fig.savefig(png, dpi=100, bbox_inches="tight")


if __name__ == "__main__":
    render(sys.argv[1], sys.argv[2])
