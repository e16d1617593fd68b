"""Rerun recording of a solve: the world, the search tree as it grew, the plan and the execution.

Entities (all under `world/`): `obstacles` (cylinders), `bounds`, `start`, `goal`, `tree/nodes`
(one expanded node per step of the `expansion` timeline, coloured by f), `tree/edges`
(simulated reference-point path of each expanded node's edge), `tree/expected` (expected arcs of
the children generated at that expansion and never simulated), `tree/rejected` (simulated edges
that collided, tipped or left the bounds, at their parent's expansion), `path` (the plan's simulated path), `executed` (the
ground-truth run; the first disturbance draw's) and `robot/<body>` (each link's pose on the
`sim_time` timeline); a closed-loop run adds `decisions/observed` and `decisions/true` (the
observed and the true pose at each decision: primitive boundaries and checks within one), `decisions/replan` (each re-plan's
waypoints from the time it was made) and, when adapting, `decisions/expected` (every gait's
corrected expected motion from the observed pose, as it changes). A tensegrity
(SUPERball) also gets `robot/rods` (one capsule-like 2-point strip per rod, its axis' end points)
and `robot/cables` (one strip per cable, site to site) on the `sim_time` timeline, in world
coordinates (`gaitplan.viz.structure`); its rod bodies then carry no shape of their own.
Outside `world/`: `notes/obstacle_contacts`, when robot geoms that collide with nothing by
default were made to collide with the obstacles (`PlanningWorld.obstacle_contacts`).
"""

from __future__ import annotations

from pathlib import Path

import matplotlib
import mujoco
import numpy as np
import rerun as rr
import rerun.blueprint as rrb

from gaitplan.errors import GaitplanError, InputError
from gaitplan.evaluate.simulator import ROD_GEOM_TYPES
from gaitplan.files import read_bytes, write_via
from gaitplan.geometry import SE2, arc_points
from gaitplan.plan.execute import Execution
from gaitplan.plan.solve import Solution
from gaitplan.viz.structure import Structure, structure_of

RRD_MAGIC = b"RRF2"  # the first bytes of every .rrd file rerun-sdk 0.41 writes

Z = 0.02  # draw planar things slightly above the floor


def _xyz(xy: np.ndarray, z: float = Z) -> np.ndarray:
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    return np.column_stack([xy, np.full(len(xy), z)])


def blueprint() -> rrb.Blueprint:
    growing = rrb.VisibleTimeRange(
        "expansion",
        start=rrb.TimeRangeBoundary.infinite(),
        end=rrb.TimeRangeBoundary.cursor_relative(),
    )
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Spatial3DView(name="search tree", origin="world", time_ranges=[growing]),
            rrb.Spatial3DView(name="execution", origin="world", contents=["-/world/tree/**"]),
        ),
        rrb.TimePanel(expanded=True),
    )


def write_recording(solution: Solution, path: str | Path, spawn: bool = False) -> Path:
    """Save the solve as an .rrd file (and open the viewer if `spawn`), written beside `path`
    and renamed over it (`gaitplan.files.write_via`: no link followed, no input replaced)."""
    if not isinstance(solution, Solution):
        raise InputError(
            f"solution must be a Solution (from gaitplan.api.solve), got {type(solution).__name__}",
            parameter="solution",
        )
    rec = rr.RecordingStream(f"gaitplan-{solution.result.scenario}-{solution.result.planner}")
    if spawn:
        rec.spawn(default_blueprint=blueprint())

    def record(tmp: Path) -> None:
        rec.save(tmp, default_blueprint=blueprint())
        _log_world(rec, solution)
        _log_tree(rec, solution)
        _log_plan(rec, solution)
        if solution.result.executed is not None:
            _log_execution(rec, solution, solution.result.executed)
            _log_decisions(rec, solution.result.executed)
        rec.flush()
        rec.disconnect()

    return write_via(path, record)


def _log_world(rec: rr.RecordingStream, sol: Solution) -> None:
    sc = sol.world.scenario
    rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
    if sc.obstacles:
        rec.log(
            "world/obstacles",
            rr.Cylinders3D(
                centers=[[c.x, c.y, c.height_m / 2] for c in sc.obstacles],
                radii=[c.radius_m for c in sc.obstacles],
                lengths=[c.height_m for c in sc.obstacles],
                colors=[[64, 115, 204]],
            ),
            static=True,
        )
    b = sc.bounds
    corners = [
        [b.xmin, b.ymin],
        [b.xmax, b.ymin],
        [b.xmax, b.ymax],
        [b.xmin, b.ymax],
        [b.xmin, b.ymin],
    ]
    rec.log("world/bounds", rr.LineStrips3D([_xyz(corners)], colors=[[120, 120, 120]]), static=True)
    s = sc.start
    rec.log(
        "world/start",
        rr.Arrows3D(
            origins=[[s.x, s.y, Z]],
            vectors=[[0.4 * np.cos(s.theta), 0.4 * np.sin(s.theta), 0]],
            colors=[[230, 230, 40]],
        ),
        static=True,
    )
    g = sc.goal
    circle = [
        [g.x + g.radius_m * np.cos(a), g.y + g.radius_m * np.sin(a)]
        for a in np.linspace(0, 2 * np.pi, 49)
    ]
    rec.log(
        "world/goal",
        rr.LineStrips3D([_xyz(circle)], colors=[[40, 200, 60]], radii=0.015),
        static=True,
    )
    if sol.world.obstacle_contacts is not None:  # what makes every robot geom hit the obstacles
        rec.log(
            "notes/obstacle_contacts", rr.TextDocument(sol.world.obstacle_contacts), static=True
        )


def _log_tree(rec: rr.RecordingStream, sol: Solution) -> None:
    tree = sol.tree
    expanded = tree.expanded()
    if not expanded:
        return
    f = np.array([n.f_s for n in expanded])
    finite = np.isfinite(f)  # the grid heuristic is infinite where the goal is out of reach
    low, high = (f[finite].min(), f[finite].max()) if finite.any() else (0.0, 0.0)
    shade = np.where(finite, (f - low) / max(high - low, 1e-9), 1.0)  # unreachable: the top
    colors = (matplotlib.colormaps["viridis"](shade)[:, :3] * 255).astype(np.uint8)
    index = np.array([n.expansion_index for n in expanded])
    positions = np.array([[n.pose.x, n.pose.y, Z] for n in expanded])
    rr.send_columns(
        "world/tree/nodes",
        indexes=[rr.TimeColumn("expansion", sequence=index)],
        columns=rr.Points3D.columns(
            positions=positions, colors=colors, radii=np.full(len(index), 0.03)
        ).partition(np.ones(len(index), dtype=int)),
        recording=rec,
    )
    children_of: dict[int, list] = {}
    for n in tree.nodes:
        if n.parent is not None:
            children_of.setdefault(n.parent, []).append(n)
    for node in expanded:
        rec.set_time("expansion", sequence=node.expansion_index)
        if node.path_xy_m is not None:
            rec.log(
                "world/tree/edges",
                rr.LineStrips3D([_xyz(node.path_xy_m)], colors=[[230, 120, 30]], radii=0.008),
            )
        kids = children_of.get(node.id, [])
        arcs = [
            _xyz(arc_points(node.pose, sol.controls.controls[c.control].expected_delta))
            for c in kids
            if not c.validated
            and c.invalid_reason is None  # rejected edges are drawn as simulated, below
            and c.expansion_index is None  # a tree vertex draws its own edge when it appears
            and sol.controls.controls[c.control].expected_delta is not None
        ]
        if arcs:
            rec.log(
                "world/tree/expected", rr.LineStrips3D(arcs, colors=[[150, 150, 210]], radii=0.004)
            )
        rejected = [_xyz(c.path_xy_m) for c in kids if c.invalid_reason and c.path_xy_m is not None]
        if rejected:
            rec.log(
                "world/tree/rejected",
                rr.LineStrips3D(rejected, colors=[[200, 30, 30]], radii=0.006),
            )
    rec.reset_time()


def _log_plan(rec: rr.RecordingStream, sol: Solution) -> None:
    if not sol.result.waypoints:
        return
    goal_node = sol.goal_node or next(n for n in sol.tree.nodes if n.reached_goal and n.validated)
    pieces = [n.path_xy_m for n in sol.tree.lineage(goal_node)[1:] if n.path_xy_m is not None]
    if pieces:
        rec.log(
            "world/path",
            rr.LineStrips3D(
                [_xyz(np.concatenate(pieces), 0.03)], colors=[[220, 30, 30]], radii=0.015
            ),
            static=True,
        )
    rec.log(
        "world/path/waypoints",
        rr.Points3D(
            _xyz([w[:2] for w in sol.result.waypoints], 0.03), radii=0.035, colors=[[220, 30, 30]]
        ),
        static=True,
    )


def _log_execution(rec: rr.RecordingStream, sol: Solution, ex: Execution) -> None:
    rec.log(
        "world/executed",
        rr.LineStrips3D([_xyz(ex.trajectory[:, :2], 0.04)], colors=[[240, 240, 240]], radii=0.01),
        static=True,
    )
    model = sol.world.model
    times = rr.TimeColumn("sim_time", duration=ex.time_s)
    structure = structure_of(model, ex.body_names, ex.body_pos, ex.body_quat)
    if structure is not None:
        _log_structure(rec, structure, times)
    drawn = () if structure is None else structure.rod_bodies
    for j, name in enumerate(ex.body_names):
        entity = f"world/robot/{name}"
        if name not in drawn:
            _log_body_shape(rec, model, name, entity)
        wxyz = ex.body_quat[:, j]
        rr.send_columns(
            entity,
            indexes=[times],
            columns=rr.Transform3D.columns(
                translation=ex.body_pos[:, j], quaternion=wxyz[:, [1, 2, 3, 0]]
            ),
            recording=rec,
        )


def _log_decisions(rec: rr.RecordingStream, ex: Execution) -> None:
    """A closed-loop run's decisions on the `sim_time` timeline: the observed pose against the
    true one at each decision (and check within a primitive), and each re-plan's waypoints at
    the time it was made; identifying, the likeliest physics whenever it changes."""
    physics = None
    for d in ex.decisions:
        rec.set_time("sim_time", duration=d.time_s)
        k = int(np.searchsorted(ex.time_s, d.time_s - 1e-9))
        true = ex.trajectory[min(k, len(ex.trajectory) - 1)]
        rec.log(
            "world/decisions/observed",
            rr.Points3D([_xyz(np.array([d.observed[:2]]))[0]], colors=[[255, 200, 0]], radii=0.03),
        )
        rec.log(
            "world/decisions/true",
            rr.Points3D([_xyz(np.array([true[:2]]))[0]], colors=[[255, 255, 255]], radii=0.02),
        )
        if d.expected_ends:  # adapting: every gait's corrected expected motion from here
            arcs = [
                arc_points(SE2(*d.observed), SE2(*d.observed).relative(SE2(*end)), 8)
                for end in d.expected_ends
            ]
            rec.log(
                "world/decisions/expected",
                rr.LineStrips3D(
                    [_xyz(a, 0.05) for a in arcs], colors=[[120, 200, 255]], radii=0.006
                ),
            )
        if d.physics is not None and d.physics != physics:  # identifying: a new likeliest guess
            physics = d.physics
            rec.log("world/decisions/physics", rr.TextLog(f"likeliest physics: {physics}"))
        if d.replanned:
            xy = np.array([w[:2] for w in d.plan_waypoints])
            rec.log(
                "world/decisions/replan",
                rr.LineStrips3D([_xyz(xy, 0.05)], colors=[[255, 120, 0]], radii=0.015),
            )
    rec.reset_time()


def _log_structure(rec: rr.RecordingStream, st: Structure, times: rr.TimeColumn) -> None:
    """Rods and cables as line strips, all of them at every sample of the run."""
    n, n_rods = st.rod_ends.shape[:2]
    rods = rr.LineStrips3D.columns(
        strips=[st.rod_ends[k, i] for k in range(n) for i in range(n_rods)],
        radii=np.tile(st.rod_radius_m, n),
        colors=np.tile(st.rod_rgb, (n, 1)),
    )
    rr.send_columns("world/robot/rods", [times], rods.partition([n_rods] * n), recording=rec)
    n_cables = len(st.cable_points)
    cables = rr.LineStrips3D.columns(
        strips=[points[k] for k in range(n) for points in st.cable_points],
        radii=np.tile(st.cable_width_m, n),
        colors=np.tile(st.cable_rgb, (n, 1)),
    )
    rr.send_columns("world/robot/cables", [times], cables.partition([n_cables] * n), recording=rec)


def _log_body_shape(rec: rr.RecordingStream, model: mujoco.MjModel, body: str, entity: str) -> None:
    body_id = model.body(body).id
    for g in range(model.ngeom):
        if model.geom_bodyid[g] != body_id:
            continue
        size, kind = model.geom_size[g], model.geom_type[g]
        color = (np.array(model.geom_rgba[g][:3]) * 255).astype(np.uint8)
        if kind == mujoco.mjtGeom.mjGEOM_BOX:
            rec.log(
                f"{entity}/shape",
                rr.Boxes3D(half_sizes=[size], colors=[color], fill_mode="solid"),
                static=True,
            )
        elif int(kind) in ROD_GEOM_TYPES:
            rec.log(
                f"{entity}/shape",
                rr.Capsules3D(
                    lengths=[2 * size[1]],
                    radii=[size[0]],
                    translations=[[0, 0, -size[1]]],
                    colors=[color],
                ),
                static=True,
            )
        return


def view(path: str | Path) -> None:
    """Open a saved recording in the viewer that ships with rerun-sdk, listening on localhost
    only. InputError unless `path` is a readable .rrd file; GaitplanError if the viewer fails.
    Recordings gaitplan writes send nothing; Rerun's viewer keeps anonymous usage analytics
    under the user's home unless turned off once with ``python -m rerun analytics disable``."""
    import os
    import subprocess
    import sys

    head = read_bytes(path, max_bytes=16)
    if Path(path).suffix != ".rrd":
        raise InputError(f"{path}: expected a Rerun recording (.rrd)", "rrd_path")
    if not head.startswith(RRD_MAGIC):
        raise InputError(
            f"{path}: not a Rerun recording (no {RRD_MAGIC.decode()} header)", "rrd_path"
        )
    viewer = subprocess.run(
        # absolute: a file named like a flag (--help.rrd) stays a file
        [sys.executable, "-m", "rerun", "--bind", "127.0.0.1", os.path.abspath(path)],
        check=False,
        stderr=subprocess.PIPE,
        text=True,
    )
    if viewer.returncode != 0:
        said = [line for line in viewer.stderr.splitlines() if line.strip()]
        reason = said[-1].strip()[-200:] if said else f"exit code {viewer.returncode}"
        raise GaitplanError(
            f"the Rerun viewer could not open {path} ({reason}); "
            "without a display, render it with tools/render_rrd.py"
        )
