"""What each gait's body sweeps over one primitive: discs in the frame of the primitive's start.

A long body (snake7's 1 m of links, SUPERball's 1.6 m rods) covers much more than the reference
point's footprint disc, so a feedback policy that checks only the disc drives the body into
obstacles. `body_sweeps` simulates every control for one primitive after one primitive of
settling into it, in the robot's own obstacle-free model, and records each robot geom as discs
relative to the reference pose at the primitive's start (`_discs`).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from gaitplan.evaluate.simulator import ROD_GEOM_TYPES, STATE_SPEC, RobotSimulator
from gaitplan.geometry import SE2
from gaitplan.plan.drive import actuator_values, prepare_model
from gaitplan.plan.world import PlanningWorld

SAMPLES_PER_PRIMITIVE = 10
AXIS_SPACING_M = 0.1  # discs along a capsule's axis at most this far apart


@dataclass(frozen=True)
class Sweep:
    """One control's body over one primitive: disc centres ``(n, 2)`` m in the start frame
    (x forward), their radii ``(n,)`` m, and the reference point's path ``(k, 2)`` m."""

    centres_m: np.ndarray
    radii_m: np.ndarray
    reference_path_m: np.ndarray
    from_rest: (
        SE2  # the first primitive's motion from the rest pose (the switch table's missing row)
    )


def body_sweeps(world: PlanningWorld) -> list[Sweep]:
    """A `Sweep` of every control of `world`'s control set, in control order."""
    spec, controls = world.spec, world.problem.controls
    model = spec.load_model(world.scenario.world)
    prepare_model(controls.drive, model, spec)
    sim = RobotSimulator(spec, model=model, world=world.scenario.world)
    data = mujoco.MjData(model)
    geoms = np.array([g for g in range(model.ngeom) if model.body_rootid[model.geom_bodyid[g]]])
    actuators = [model.actuator(a).id for a in spec.actuators]
    n = sim.steps(controls.duration_s)
    stride = max(1, n // SAMPLES_PER_PRIMITIVE)
    sweeps = []
    for control in controls.controls:
        mujoco.mj_setState(model, data, sim.rest_state, STATE_SPEC)
        mujoco.mj_forward(model, data)
        values, _ = actuator_values(
            controls.drive, sim, world.start_state.cpg, control.params, 2 * n
        )
        centres, radii, path, settle_path = [], [], [], []
        frame = None
        for k in range(2 * n):
            if k % stride == 0:
                pose = sim.pose_of(_state(model, data))
                settle_path.append((pose.x, pose.y))
            if k == n:
                travel = sim.travel_heading_rad(np.array(settle_path), stride * sim.dt_s)
                pose = sim.pose_of(_state(model, data))
                frame = pose if travel is None else SE2(pose.x, pose.y, travel)
            if frame is not None and (k - n) % stride == 0:
                c, r = _discs(model, data, geoms)
                centres.append(c)
                radii.append(r)
                pose = sim.pose_of(_state(model, data))
                path.append((pose.x, pose.y))
            data.ctrl[actuators] = values[0, k]
            mujoco.mj_step(model, data)
        c, r = _discs(model, data, geoms)
        pose = sim.pose_of(_state(model, data))
        centres.append(c)
        radii.append(r)
        path.append((pose.x, pose.y))
        to_start = frame.inverse()
        rest = sim.pose_of(sim.rest_state)
        sweeps.append(
            Sweep(
                _in_frame(to_start, np.concatenate(centres)),
                np.concatenate(radii),
                _in_frame(to_start, np.array(path)),
                rest.relative(frame),
            )
        )
    return sweeps


def _in_frame(to_start, xy: np.ndarray) -> np.ndarray:
    c, s = np.cos(to_start.theta), np.sin(to_start.theta)
    return xy @ np.array([[c, s], [-s, c]]) + [to_start.x, to_start.y]


def _discs(model, data, geoms: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Discs (centres ``(n, 2)``, radii ``(n,)``) covering the robot geoms' horizontal shadow:
    capsules and cylinders as discs along their axis, boxes as discs along their longest
    horizontal edge (radius the other two edges' shadow), spheres as themselves, other shapes
    as their bounding sphere."""
    centres, radii = [], []
    for g in geoms:
        kind, size, pos = int(model.geom_type[g]), model.geom_size[g], data.geom_xpos[g]
        axes = data.geom_xmat[g].reshape(3, 3)
        if kind in ROD_GEOM_TYPES:
            _chain(centres, radii, pos[:2], size[1] * axes[:2, 2], size[0])
        elif kind == mujoco.mjtGeom.mjGEOM_BOX:
            half_edges = (axes[:2, :] * size[:3]).T  # each edge's horizontal half-shadow (3, 2)
            lengths = np.hypot(half_edges[:, 0], half_edges[:, 1])
            longest = int(np.argmax(lengths))
            rest = float(lengths.sum() - lengths[longest])
            _chain(centres, radii, pos[:2], half_edges[longest], rest)
        elif kind == mujoco.mjtGeom.mjGEOM_SPHERE:
            centres.append(pos[:2])
            radii.append(size[0])
        else:
            centres.append(pos[:2])
            radii.append(model.geom_rbound[g])
    return np.array(centres), np.array(radii)


def _chain(centres: list, radii: list, centre, half_axis: np.ndarray, radius_m: float) -> None:
    """Discs at most `AXIS_SPACING_M` apart along the segment ``centre ± half_axis`` (m), each
    covering what lies within `radius_m` of the segment between it and its neighbours."""
    half = float(np.hypot(*half_axis))
    n = max(2, int(np.ceil(2 * half / AXIS_SPACING_M)) + 1)
    spacing = 2 * half / (n - 1)
    for t in np.linspace(-1.0, 1.0, n):
        centres.append(centre + t * half_axis)
        radii.append(float(np.hypot(radius_m, spacing / 2)))


def _state(model, data) -> np.ndarray:
    out = np.empty(mujoco.mj_stateSize(model, STATE_SPEC))
    mujoco.mj_getState(model, data, out, STATE_SPEC)
    return out
