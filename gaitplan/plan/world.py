"""The physical world of a scenario: robot + cylinder obstacles in one MuJoCo model, and edges.

Obstacles are real geoms in a static body `obstacles`; a contact sensor between the robot's
subtree and that body tells an edge whether the robot touched one. An edge applies one gait for a
duration from a full simulator + CPG state, exactly where its parent ended.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from gaitplan.evaluate.simulator import STATE_SPEC, TOUCH_SENSOR, RobotSimulator
from gaitplan.geometry import SE2
from gaitplan.plan.scenario import Scenario
from gaitplan.robots.spec import RobotSpec

OBSTACLE_RGBA = "0.25 0.45 0.8 1"


def world_mjcf(spec: RobotSpec, scenario: Scenario) -> str:
    """The robot's MJCF with the scenario's cylinders and an obstacle-contact sensor added."""
    xml = spec.mjcf_text()
    geoms = "".join(
        f'<geom name="obstacle{i}" type="cylinder" pos="{c.x} {c.y} {c.height_m / 2}" '
        f'size="{c.radius_m} {c.height_m / 2}" contype="1" conaffinity="3" rgba="{OBSTACLE_RGBA}"/>'
        for i, c in enumerate(scenario.obstacles)
    )
    if geoms:
        xml = xml.replace("</worldbody>", f'<body name="obstacles">{geoms}</body></worldbody>', 1)
        root = spec.reference_bodies[0]
        sensor = (
            f'<contact name="{TOUCH_SENSOR}" subtree1="{root}" body2="obstacles" data="found"/>'
        )
        xml = xml.replace("</sensor>", f"{sensor}</sensor>", 1)
    return xml


@dataclass(frozen=True)
class SimState:
    """Everything needed to continue a rollout exactly: MuJoCo full physics + CPG oscillators."""

    physics: np.ndarray
    cpg: np.ndarray


@dataclass(frozen=True)
class Edge:
    """One simulated gait application."""

    valid: bool
    reason: str | None  # collision | out_of_bounds | tipped | diverged
    end_pose: SE2
    end_state: SimState
    path_xy_m: np.ndarray  # (n, 2) reference point, every 20 ms, start included
    reached_goal: bool
    duration_s: float


class PlanningWorld:
    """MuJoCo model of robot + obstacles with the start state placed at the scenario's start."""

    def __init__(
        self, spec: RobotSpec, scenario: Scenario, seed: int | None = None, drive: str = "cpg"
    ) -> None:
        self.spec = spec
        self.scenario = scenario
        self.drive = drive
        self.model = mujoco.MjModel.from_xml_string(world_mjcf(spec, scenario))
        if drive == "torque":
            servos_to_motors(self.model, spec)
        self.simulator = RobotSimulator(spec, model=self.model)
        rng = np.random.default_rng(scenario.seed if seed is None else seed)
        self.start_state = SimState(
            place_at(self.simulator, self.simulator.rest_state, scenario.start),
            self.simulator.cpg.initial_state(rng),
        )
        self.start_pose = pose_of(self.simulator, self.start_state.physics)
        self.physics_propagations = 0
        self.sim_time_s = 0.0

    def simulate(self, parent: SimState, params, duration_s: float) -> Edge:
        n_steps = self.simulator.steps(duration_s)
        if self.drive == "torque":
            torques = np.broadcast_to(np.asarray(params, dtype=float), (1, n_steps, len(params)))
            trace, physics = self.simulator.rollout_actuators(parent.physics, torques)
            end_state = SimState(physics[0], parent.cpg)
        else:
            result = self.simulator.rollout(parent.physics, parent.cpg, params, n_steps)
            trace = result.trace
            end_state = SimState(result.physics_state[0], result.cpg_state[0])
        self.physics_propagations += 1
        self.sim_time_s += n_steps * self.simulator.dt_s
        xy = trace.reference_xy_m[0]
        end_pose = SE2(xy[-1, 0], xy[-1, 1], trace.heading_rad[0, -1])
        reason = None
        if trace.diverged[0]:
            reason = "diverged"
        elif trace.touched is not None and trace.touched[0]:
            reason = "collision"
        elif (trace.up_z[0] < self.spec.stability.min_up_z).any():
            reason = "tipped"
        elif not all(self.scenario.bounds.contains(x, y) for x, y in xy):
            reason = "out_of_bounds"
        goal = self.scenario.goal
        reached = reason is None and bool(
            (np.hypot(xy[:, 0] - goal.x, xy[:, 1] - goal.y) <= goal.radius_m).any()
        )
        return Edge(
            valid=reason is None,
            reason=reason,
            end_pose=end_pose,
            end_state=end_state,
            path_xy_m=xy,
            reached_goal=reached,
            duration_s=n_steps * self.simulator.dt_s,
        )


def servos_to_motors(model: mujoco.MjModel, spec: RobotSpec) -> None:
    """Turn the spec's position servos into torque motors (ctrl in N·m, within forcerange)."""
    for name in spec.actuators:
        a = model.actuator(name).id
        model.actuator_gainprm[a, :] = 0.0
        model.actuator_gainprm[a, 0] = 1.0
        model.actuator_biasprm[a, :] = 0.0
        model.actuator_ctrlrange[a] = model.actuator_forcerange[a]
        model.actuator_ctrllimited[a] = 1


def pose_of(sim: RobotSimulator, physics_state: np.ndarray) -> SE2:
    """Reference point and heading of the robot in a full physics state."""
    trace = sim.trace_of_state(physics_state)
    return SE2(
        trace.reference_xy_m[0, 0, 0], trace.reference_xy_m[0, 0, 1], trace.heading_rad[0, 0]
    )


def place_at(sim: RobotSimulator, physics_state: np.ndarray, target: SE2) -> np.ndarray:
    """Move/rotate every free body rigidly about z so the robot's pose becomes `target`."""
    model = sim.model
    current = pose_of(sim, physics_state)
    delta = target.theta - current.theta
    c, s = np.cos(delta), np.sin(delta)
    rot = np.array([[c, -s], [s, c]])
    qz = np.array([np.cos(delta / 2), 0.0, 0.0, np.sin(delta / 2)])
    data = mujoco.MjData(model)
    mujoco.mj_setState(model, data, physics_state, STATE_SPEC)
    for j in range(model.njnt):
        if model.jnt_type[j] != mujoco.mjtJoint.mjJNT_FREE:
            continue
        a, v = model.jnt_qposadr[j], model.jnt_dofadr[j]
        p = data.qpos[a : a + 2] - [current.x, current.y]
        data.qpos[a : a + 2] = rot @ p + [target.x, target.y]
        quat = np.empty(4)
        mujoco.mju_mulQuat(quat, qz, data.qpos[a + 3 : a + 7].copy())
        data.qpos[a + 3 : a + 7] = quat
        data.qvel[v : v + 2] = rot @ data.qvel[v : v + 2]
    out = np.empty_like(physics_state)
    mujoco.mj_getState(model, data, out, STATE_SPEC)
    return out
