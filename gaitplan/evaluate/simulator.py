"""Physics rollouts of a robot driven by its CPG: the one place gaitplan steps MuJoCo.

The CPG is open-loop, so its setpoints for the whole horizon are computed first and the physics
runs in one `mujoco.rollout` call (threads over the batch). A rollout starts from any full
simulator state plus CPG state, which is what lets the planner chain gaits exactly.

A simulator lives in one `World` (gravity, floor friction, terrain). On a heightfield the robot
is lifted, before it settles, so that its lowest point clears the highest ground under it, and
`placed_at` moves it to a new pose the same way; positions, velocities and headings are always
measured in the horizontal (ground) plane: the reference point's x, y and the heading of its
horizontal direction, whatever the local slope.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass
from functools import cached_property

import mujoco
import mujoco.rollout
import numpy as np

from gaitplan.cpg import make_cpg
from gaitplan.errors import InputError
from gaitplan.geometry import SE2
from gaitplan.robots.roots import find_roots, move_roots
from gaitplan.robots.spec import HeadingKind, RobotSpec
from gaitplan.worlds import EARTH, World

STATE_SPEC = mujoco.mjtState.mjSTATE_FULLPHYSICS
TOUCH_SENSOR = "touch_obstacles"  # optional contact sensor: robot subtree vs the obstacles body
GROUND_GAP_M = 0.005  # on terrain, a robot being placed starts this far above the highest ground
SAMPLE_STRIDE = 4  # physics steps between two samples of a rollout's trace
MAX_SPEED = 1000.0  # any generalised velocity above this (m/s or rad/s) counts as divergence


@dataclass(frozen=True)
class Trace:
    """What a rollout measured, sampled every `sample_dt_s` from the rollout's start.

    reference_xy_m ``(B, n, 2)``, heading_rad ``(B, n)`` (unwrapped), up_z ``(B, n)`` (z component
    of the reference body's up axis), diverged ``(B,)``. Sample k is the state after k·stride steps.
    """

    sample_dt_s: float
    reference_xy_m: np.ndarray
    heading_rad: np.ndarray
    up_z: np.ndarray
    diverged: np.ndarray
    touched: np.ndarray | None = None  # (B,) any obstacle contact, if the model has a touch sensor
    # (B,) the first step whose state touches an obstacle (n_steps: none), with `touched`
    touch_step: np.ndarray | None = None

    @property
    def n_samples(self) -> int:
        return self.heading_rad.shape[1]


@dataclass(frozen=True)
class RolloutResult:
    trace: Trace
    physics_state: np.ndarray  # (B, nstate) after the last step
    cpg_state: np.ndarray  # (B, ncpg) after the last step
    setpoints: np.ndarray  # (B, n_steps, n_actuators)


# geom types whose shape is an axis with a radius (compare `int(model.geom_type[g])`: a numpy
# int is not `in` a tuple of mjtGeom members, though it is `==` each)
ROD_GEOM_TYPES = (int(mujoco.mjtGeom.mjGEOM_CAPSULE), int(mujoco.mjtGeom.mjGEOM_CYLINDER))


def robot_geoms(model: mujoco.MjModel, roots) -> np.ndarray:
    """Ids of the geoms of every body below one of `roots` (`gaitplan.robots.roots.Roots`)."""
    bodies = roots.bodies(model)
    return np.array(
        [g for g in range(model.ngeom) if int(model.body_rootid[model.geom_bodyid[g]]) in bodies],
        dtype=int,
    )


class RobotSimulator:
    """MuJoCo model + CPG of one robot, with `n_threads` MjData for batched rollouts."""

    def __init__(
        self,
        spec: RobotSpec,
        model: mujoco.MjModel | None = None,
        n_threads: int = 1,
        world: World | None = None,
    ):
        """`model` (already compiled in `world`, e.g. with obstacles) overrides the robot's own."""
        self.spec = spec
        self.world = EARTH if world is None else world
        self.model = model if model is not None else spec.load_model(self.world)
        self.cpg = make_cpg(spec)
        self.n_threads = n_threads
        self.roots = find_roots(self.model, f"robot {spec.name}")
        if self.roots.planar and self.world.terrain is not None:
            joints = ", ".join(
                self.model.joint(int(j)).name
                for r in self.roots.planar
                for j in (*r.slides, r.hinge)
            )
            raise InputError(
                f"world {self.world.name}: robot {spec.name} has a planar root (joints {joints}) "
                f"that cannot follow terrain; use a world without terrain"
            )
        self._datas = [mujoco.MjData(self.model) for _ in range(n_threads)]
        self.dt_s = float(self.model.opt.timestep)
        m = self.model
        self._actuator_ids = np.array([m.actuator(name).id for name in spec.actuators])
        self._ref_adr = [self._sensor_slice(f"com_{b}") for b in spec.reference_bodies]
        self._heading_adr = (
            [self._sensor_slice(f"xaxis_{b}") for b in spec.reference_bodies]
            if spec.heading_kind is HeadingKind.BODY_AXES
            else []
        )
        self._up_adr = self._sensor_slice(f"up_{spec.reference_bodies[0]}")
        self._touch_adr = (
            self._sensor_slice(TOUCH_SENSOR)
            if mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SENSOR, TOUCH_SENSOR) >= 0
            else None
        )
        self._ref_mass = np.array([m.body(b).mass[0] for b in spec.reference_bodies])
        self.state_size = mujoco.mj_stateSize(m, STATE_SPEC)
        self._qvel_slice = slice(1 + m.nq, 1 + m.nq + m.nv)
        self.physics_wall_s = 0.0  # wall time spent inside mujoco.rollout, for benchmarks

    def _sensor_slice(self, name: str) -> slice:
        sensor = self.model.sensor(name)
        return slice(int(sensor.adr[0]), int(sensor.adr[0] + sensor.dim[0]))

    def touches_obstacle(self, data: mujoco.MjData) -> bool:
        """Whether the robot touched an obstacle in `data`'s last step: the model's contact
        sensor `TOUCH_SENSOR`, the check the rollouts' `Trace.touched` makes (False without one)."""
        return self._touch_adr is not None and bool((data.sensordata[self._touch_adr] > 0).any())

    def steps(self, duration_s: float) -> int:
        return int(round(duration_s / self.dt_s))

    @cached_property
    def rest_state(self) -> np.ndarray:
        """Full physics state after the robot has settled on the floor at its rest setpoints."""
        data = mujoco.MjData(self.model)
        mujoco.mj_resetData(self.model, data)
        data.ctrl[:] = 0.0
        data.ctrl[self._actuator_ids] = self.cpg.rest_setpoints()
        if self.world.terrain is not None:
            mujoco.mj_forward(self.model, data)
            x, y = self._free_body_centre_xy(data)
            _, highest = self.world.height_range_in_disc_m(x, y, self._extent_m(data, x, y))
            self._shift_free_bodies(data, highest + GROUND_GAP_M - self._lowest_point_z_m(data))
            mujoco.mj_forward(self.model, data)
        for _ in range(self.steps(self.spec.rest_settle_s)):
            mujoco.mj_step(self.model, data)
        data.time = 0.0
        state = np.empty(self.state_size)
        mujoco.mj_getState(self.model, data, state, STATE_SPEC)
        return state

    def rollout(
        self,
        physics_state: np.ndarray,
        cpg_state: np.ndarray,
        params: np.ndarray,
        n_steps: int,
        sample_stride: int = SAMPLE_STRIDE,
    ) -> RolloutResult:
        """Drive each batch row with its parameters for `n_steps` physics steps.

        physics_state ``(B, nstate)``, cpg_state ``(B, ncpg)``, params ``(B, n_params)``.
        """
        params = np.atleast_2d(np.asarray(params, dtype=float))
        physics_state = np.atleast_2d(physics_state)
        cpg_state = np.atleast_2d(cpg_state)
        batch = params.shape[0]
        physics_state = np.broadcast_to(physics_state, (batch, self.state_size))
        cpg_state = np.broadcast_to(cpg_state, (batch, cpg_state.shape[1]))
        setpoints, cpg_final = self.cpg.run(cpg_state, params, n_steps, self.dt_s)
        trace, final = self.rollout_actuators(physics_state, setpoints, sample_stride)
        return RolloutResult(trace, final, cpg_final, setpoints)

    def rollout_actuators(
        self,
        physics_state: np.ndarray,
        actuator_values: np.ndarray,
        sample_stride: int = SAMPLE_STRIDE,
        keep_steps: tuple[int, ...] = (),
        models: list[mujoco.MjModel] | None = None,
    ) -> tuple[Trace, np.ndarray]:
        """Open-loop rollout of given values for the spec's actuators ``(B, n_steps, n_act)``.

        Returns the trace and the final physics state ``(B, nstate)``; with `keep_steps` (each
        in 1 … n_steps), the states after those steps ``(B, len(keep_steps), nstate)`` instead.
        `models`: one model per row (copies of this one with other physical parameters).
        """
        batch, n_steps, _ = actuator_values.shape
        physics_state = np.broadcast_to(np.atleast_2d(physics_state), (batch, self.state_size))
        control = np.zeros((batch, n_steps, self.model.nu))
        control[:, :, self._actuator_ids] = actuator_values
        t0 = time.perf_counter()
        state, sensordata = mujoco.rollout.rollout(
            self.model if models is None else list(models),
            self._datas,
            np.ascontiguousarray(physics_state),
            control,
            initial_warmstart=np.zeros((batch, self.model.nv)),
            chunk_size=max(1, batch // max(1, 2 * self.n_threads)),
        )
        self.physics_wall_s += time.perf_counter() - t0
        trace = self._trace(physics_state, state, sensordata, sample_stride)
        if keep_steps:
            return trace, state[:, [k - 1 for k in keep_steps], :].copy()
        return trace, state[:, -1, :].copy()

    def _trace(self, state0, state, sensordata, stride) -> Trace:
        batch, n_steps, _ = state.shape
        expected_time = state0[:, :1] + self.dt_s * np.arange(1, n_steps + 1)[None, :]
        # NaN fails every comparison below, so no full-array isfinite/nan_to_num passes are
        # needed: MuJoCo's silent reset shows in the time column, a blow-up in the speeds.
        time_ok = (np.abs(state[:, :, 0] - expected_time) <= 0.5 * self.dt_s).all(axis=1)
        speed_ok = (np.abs(state[:, :, self._qvel_slice]) <= MAX_SPEED).all(axis=(1, 2))
        final_ok = np.isfinite(state[:, -1, :]).all(axis=1)
        # MuJoCo computes sensors at the start of each step, so sensordata[:, j] describes the
        # state after j steps (j = 0 is the initial state); the final state needs its own pass.
        if n_steps % stride:
            raise ValueError(f"rollout of {n_steps} steps is not a multiple of the stride {stride}")
        final_sensors = self._sensors_of(state[:, -1, :])
        sampled = np.concatenate([sensordata[:, ::stride, :], final_sensors[:, None, :]], axis=1)
        sensors_ok = np.isfinite(sampled).all(axis=(1, 2))
        diverged = ~(time_ok & speed_ok & final_ok & sensors_ok)
        if not sensors_ok.all():
            sampled = np.nan_to_num(sampled)
        touched = touch_step = None
        if self._touch_adr is not None:
            contact = sensordata[:, :, self._touch_adr][:, :, 0] > 0  # (B, n_steps)
            touched = contact.any(axis=1)
            touch_step = np.where(touched, contact.argmax(axis=1), n_steps)
        trace = self._measure(sampled, diverged, touched, self.dt_s * stride)
        return dataclasses.replace(trace, touch_step=touch_step)

    def _measure(self, sampled, diverged, touched, sample_dt_s) -> Trace:
        weights = self._ref_mass / self._ref_mass.sum()
        ref = sum(w * sampled[:, :, s][:, :, :2] for w, s in zip(weights, self._ref_adr))
        if self.spec.heading_kind is HeadingKind.BODY_AXES:
            axes = sum(sampled[:, :, s][:, :, :2] for s in self._heading_adr)
        else:
            axes = self._travel_direction(ref, sample_dt_s)
        heading = np.unwrap(np.arctan2(axes[:, :, 1], axes[:, :, 0]), axis=1)
        up_z = sampled[:, :, self._up_adr][:, :, 2]
        return Trace(sample_dt_s, ref, heading, up_z, diverged, touched)

    def trace_of_state(self, physics_state: np.ndarray) -> Trace:
        """A one-sample trace of a state (pose, up axis) without stepping."""
        state = np.atleast_2d(physics_state)
        sensors = self._sensors_of(state)[:, None, :]
        return self._measure(sensors, np.zeros(len(state), dtype=bool), None, 0.0)

    def pose_of(self, physics_state: np.ndarray) -> SE2:
        """Reference point (m) and heading (rad) of the robot in one full physics state."""
        trace = self.trace_of_state(physics_state)
        return SE2(
            trace.reference_xy_m[0, 0, 0], trace.reference_xy_m[0, 0, 1], trace.heading_rad[0, 0]
        )

    def placed_at(
        self, physics_state: np.ndarray, target: SE2, current: SE2 | None = None
    ) -> np.ndarray:
        """`physics_state` with every root (free joints, planar roots: `gaitplan.robots.roots`)
        moved/rotated rigidly about z so that the robot's pose becomes `target`; velocities
        rotate with it. `current` is the state's pose when it is known from its path: one
        state has no direction of travel, so a travel-direction robot's `pose_of` reads
        heading 0 whatever way it rolls."""
        model = self.model
        current = self.pose_of(physics_state) if current is None else current
        data = mujoco.MjData(model)
        mujoco.mj_setState(model, data, physics_state, STATE_SPEC)
        move_roots(
            model,
            data,
            self.roots,
            np.array([current.x, current.y]),
            target.theta - current.theta,
            np.array([target.x, target.y]),
        )
        if self.world.terrain is not None:
            # Conservative: every point was above the lowest ground under the old pose; lift so
            # the robot's lowest point clears the highest ground under the new one.
            old = mujoco.MjData(model)
            mujoco.mj_setState(model, old, physics_state, STATE_SPEC)
            mujoco.mj_forward(model, old)
            mujoco.mj_forward(model, data)
            radius = self._extent_m(old, current.x, current.y)
            lowest, _ = self.world.height_range_in_disc_m(current.x, current.y, radius)
            _, highest = self.world.height_range_in_disc_m(target.x, target.y, radius)
            clearance = max(self._lowest_point_z_m(old) - lowest, 0.0) + GROUND_GAP_M
            self._shift_free_bodies(data, highest - self._lowest_point_z_m(data) + clearance)
        out = np.empty_like(physics_state)
        mujoco.mj_getState(model, data, out, STATE_SPEC)
        return out

    @cached_property
    def _robot_geoms(self) -> np.ndarray:
        """Geoms of the bodies that hang from a root (not the floor, not obstacles)."""
        return robot_geoms(self.model, self.roots)

    def _free_body_centre_xy(self, data: mujoco.MjData) -> tuple[float, float]:
        """Mean x, y of the robot's geoms (before the reference sensors are trusted), m."""
        xy = data.geom_xpos[self._robot_geoms, :2].mean(axis=0)
        return float(xy[0]), float(xy[1])

    def _extent_m(self, data: mujoco.MjData, x: float, y: float) -> float:
        """Radius of a vertical cylinder about (x, y) holding every robot geom, m."""
        g = self._robot_geoms
        reach = np.hypot(data.geom_xpos[g, 0] - x, data.geom_xpos[g, 1] - y)
        return float((reach + self.model.geom_rbound[g]).max())

    def _lowest_point_z_m(self, data: mujoco.MjData) -> float:
        """A lower bound on the robot's lowest point, m: exact for spheres, capsules and boxes
        (a cylinder counts as a capsule), the bounding sphere for other shapes."""
        m, lows = self.model, []
        for g in self._robot_geoms:
            z, size = data.geom_xpos[g, 2], m.geom_size[g]
            axes_z = np.abs(data.geom_xmat[g].reshape(3, 3)[2])  # |z| of the geom's own axes
            kind = m.geom_type[g]
            if kind == mujoco.mjtGeom.mjGEOM_SPHERE:
                lows.append(z - size[0])
            elif int(kind) in ROD_GEOM_TYPES:
                lows.append(z - axes_z[2] * size[1] - size[0])
            elif kind == mujoco.mjtGeom.mjGEOM_BOX:
                lows.append(z - float(axes_z @ size))
            else:
                lows.append(z - m.geom_rbound[g])
        return float(min(lows))

    def _shift_free_bodies(self, data: mujoco.MjData, dz_m: float) -> None:
        model = self.model
        for j in range(model.njnt):
            if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE:
                data.qpos[model.jnt_qposadr[j] + 2] += dz_m

    def travel_heading_rad(self, xy: np.ndarray, sample_dt_s: float) -> float | None:
        """For a travel-direction robot, the heading (rad) at the last of the reference points
        ``(n, 2)`` sampled every `sample_dt_s`, as a trace ending there reads it (the
        displacement over the last half window); None for body-axes robots or one point."""
        if self.spec.heading_kind is not HeadingKind.TRAVEL_DIRECTION or len(xy) < 2:
            return None
        d = self._travel_direction(np.asarray(xy)[None], sample_dt_s)[0, -1]
        return float(np.arctan2(d[1], d[0]))

    def _travel_direction(self, xy: np.ndarray, sample_dt_s: float) -> np.ndarray:
        """Displacement ``(B, n, 2)`` over a centred window (shortened at the ends of the trace).

        A single sample has no direction of travel: it gets (0, 0), i.e. heading 0.
        """
        if xy.shape[1] < 2:
            return np.zeros_like(xy)
        half = max(1, int(round(0.5 * self.spec.heading_window_s / sample_dt_s)))
        k = np.arange(xy.shape[1])
        ahead = np.minimum(k + half, len(k) - 1)
        behind = np.maximum(k - half, 0)
        return xy[:, ahead] - xy[:, behind]

    def _sensors_of(self, state0: np.ndarray) -> np.ndarray:
        data = self._datas[0]
        out = np.empty((state0.shape[0], self.model.nsensordata))
        for i, s in enumerate(state0):
            mujoco.mj_setState(self.model, data, s, STATE_SPEC)
            mujoco.mj_forward(self.model, data)
            out[i] = data.sensordata
        return out
