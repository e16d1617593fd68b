"""Ground truth: run the robot in MuJoCo, one primitive at a time, and see what happens.

`RobotRun` is the executed robot: a plain `mj_step` loop over the CPG's setpoints in the world of
one disturbance draw (the nominal model itself when there is none), with the world's contact
sensor (any body against the obstacles, the same definition the physics rollouts use) deciding
collisions, so an expected-propagation planner cannot grade its own homework. What an executor
may see of it is `RobotRun.observe()`: the pose, with the draw's estimate noise, never the state.

Each primitive starts from the physics state alone, as the planner's rollouts do: the constraint
solver's warm start (`qacc_warmstart`, a solver cache that `STATE_SPEC` does not hold) is cleared
at every primitive boundary. Carried over instead, it is a numerical perturbation that, on
contact-rich ground, moved the snake up to 2 m off a physics-checked plan
(tools/experiments/world_transfer/warmstart.py).

The run ends at the end of the primitive in which the reference point entered the goal disc, or
touched an obstacle, or tipped over; it reached the goal if it entered the disc and touched no
obstacle in the whole run (as open-loop execution always counted it).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from gaitplan.evaluate.simulator import SAMPLE_STRIDE, STATE_SPEC, RobotSimulator
from gaitplan.geometry import SE2, wrap_angle
from gaitplan.plan.damage import compile_damaged
from gaitplan.plan.disturbance import DisturbanceDraw
from gaitplan.plan.drive import actuator_values, prepare_model
from gaitplan.plan.scenario import Scenario
from gaitplan.plan.world import PlanningWorld, obstacles_collide, world_mjcf
from gaitplan.robots.spec import HeadingKind
from gaitplan.worlds import compile_mjcf

SAMPLE_EVERY_STEPS = SAMPLE_STRIDE  # executed samples line up with the rollouts' trace


@dataclass(frozen=True)
class Decision:
    """One executor decision: when (s), the pose it observed (x m, y m, θ rad), the gait it
    chose (None: it stopped), how long deciding took (s, wall clock) and whether it re-planned
    (with the new plan's waypoints ``(k, 3)``). The gait runs for `duration_s` (None: one
    primitive) before the next decision; `continued`: a check within a primitive that let the
    running gait carry on (no new primitive starts); `primitive_s`: how long the primitive a
    new decision starts lasts (None: the control set's primitive; a plan's short primitive)."""

    time_s: float
    observed: tuple[float, float, float]
    control: int | None
    latency_s: float
    replanned: bool = False
    plan_waypoints: tuple[tuple[float, float, float], ...] = ()
    # adapting: the error (m) of the corrected prediction of the primitive that just ended,
    # and every gait's corrected expected end pose from here (x m, y m, θ rad)
    prediction_error_m: float | None = None
    expected_ends: tuple[tuple[float, float, float], ...] = ()
    duration_s: float | None = None
    continued: bool = False
    primitive_s: float | None = None
    physics: str | None = None  # identifying: the likeliest guess of the world's physics


@dataclass(frozen=True)
class Execution:
    """The MuJoCo ground truth of an executed run: goal reached, collided, tipped, final
    and closest distance to the goal disc (m), time to goal (s, None if not reached), and the
    motion: `time_s` ``(n,)``, `trajectory` ``(n, 3)`` reference x m, y m, heading rad,
    `body_pos` ``(n, n_bodies, 3)`` m and `body_quat` ``(n, n_bodies, 4)`` wxyz of the bodies
    named in `body_names`; the executor's `decisions` and the draw it ran in (None: nominal)."""

    reached_goal: bool
    collided: bool
    tipped: bool
    final_distance_m: float
    min_distance_m: float
    time_s: np.ndarray  # (n,)
    trajectory: np.ndarray  # (n, 3) reference x, y, heading
    body_names: tuple[str, ...]
    body_pos: np.ndarray  # (n, n_bodies, 3)
    body_quat: np.ndarray  # (n, n_bodies, 4) wxyz
    time_to_goal_s: float | None = None
    collision_time_s: float | None = None  # first obstacle contact, s from the start
    executor: str = "open-loop"
    decisions: tuple[Decision, ...] = ()
    draw: int | None = None

    @property
    def replans(self) -> int:
        return sum(d.replanned for d in self.decisions)

    def to_dict(self) -> dict:
        """The outcome flags and distances, and the trajectory rounded to 10 µm / 10 µrad."""
        summary = ("reached_goal", "collided", "tipped", "final_distance_m", "min_distance_m")
        out = {name: getattr(self, name) for name in summary}
        out["time_to_goal_s"] = self.time_to_goal_s
        out["collision_time_s"] = self.collision_time_s
        out["executor"] = self.executor
        out["trajectory"] = [[round(float(v), 5) for v in row] for row in self.trajectory]
        if self.executor != "open-loop":
            out["replans"] = self.replans
            out["decisions"] = [
                {
                    "time_s": round(d.time_s, 6),
                    "observed": [round(v, 5) for v in d.observed],
                    "gait": d.control,
                    "latency_s": d.latency_s,
                    "replanned": d.replanned,
                    "prediction_error_m": d.prediction_error_m,
                    "continued": d.continued,
                }
                for d in self.decisions
            ]
        if self.draw is not None:
            out["draw"] = self.draw
        return out


@dataclass
class _Primitive:
    """The primitive running: its parameters, the CPG state it started from, its setpoints
    ``(n_steps, n_act)``, the CPG state at its end, and how many steps have run."""

    params: np.ndarray
    cpg_start: np.ndarray
    setpoints: np.ndarray
    cpg_end: np.ndarray
    steps_run: int = 0


class RobotRun:
    """The robot executing in the world of `draw` (None: the nominal model of `nominal`),
    started at the scenario's start plus the draw's start error, one primitive at a time."""

    def __init__(
        self,
        nominal: PlanningWorld,
        draw: DisturbanceDraw | None = None,
        scenario: Scenario | None = None,
    ) -> None:
        """`scenario` is the executed one (default: the planner's); the planner may have
        planned among grown obstacles (`PlanningProblem.with_clearance`)."""
        self.nominal, self.draw = nominal, draw
        spec = nominal.spec
        self.scenario = scenario = nominal.scenario if scenario is None else scenario
        self.drive = nominal.problem.controls.drive
        if draw is None and scenario is nominal.scenario:
            self.model, self.simulator = nominal.model, nominal.simulator
            physics = nominal.start_state.physics
        elif draw is None:
            self.model = compile_mjcf(world_mjcf(spec, scenario), scenario.world)
            prepare_model(self.drive, self.model, spec)
            self.simulator = RobotSimulator(spec, model=self.model, world=scenario.world)
            obstacles_collide(self.model, self.simulator, scenario)
            physics = nominal.start_state.physics
        else:
            world = draw.disturbance.world or scenario.world
            damage = draw.disturbance.damage
            xml = world_mjcf(spec, scenario)
            self.model = (
                compile_mjcf(xml, world)
                if damage is None
                else compile_damaged(xml, world, damage, spec)
            )
            prepare_model(self.drive, self.model, spec)
            self._apply_scales(draw)
            self.simulator = RobotSimulator(spec, model=self.model, world=world)
            obstacles_collide(self.model, self.simulator, scenario)
            dx, dy, dtheta = draw.start_error
            s = scenario.start
            start = SE2(s.x + dx, s.y + dy, wrap_angle(s.theta + dtheta))
            physics = self.simulator.placed_at(self.simulator.rest_state, start)
        model = self.model
        self.data = mujoco.MjData(model)
        mujoco.mj_setState(model, self.data, physics, STATE_SPEC)
        mujoco.mj_forward(model, self.data)
        self._cpg_at_start = nominal.start_state.cpg.copy()
        self._primitive: _Primitive | None = None
        self.bodies = tuple(spec.reference_bodies)
        self._body_ids = [model.body(b).id for b in self.bodies]
        self._actuators = np.array([model.actuator(a).id for a in spec.actuators])
        lo, hi = model.actuator_ctrlrange[self._actuators].T
        self._ctrl_limited = model.actuator_ctrllimited[self._actuators].astype(bool)
        self._ctrl_lo, self._ctrl_hi = lo, hi
        self._ctrl_span = np.where(self._ctrl_limited, hi - lo, 1.0)
        self._robot_mass_kg = float(model.body_subtreemass[0])
        self._push_left_steps = 0
        self._push_force = np.zeros(3)
        self.times, self.poses, self.pos, self.quat = [], [], [], []
        self.collided = self.tipped = False
        self.time_to_goal_s: float | None = None
        self.collision_time_s: float | None = None
        self._step = 0
        travel = spec.heading_kind is HeadingKind.TRAVEL_DIRECTION
        sample_dt_s = SAMPLE_EVERY_STEPS * self.simulator.dt_s
        self._travel_window = int(spec.heading_window_s / sample_dt_s) + 2 if travel else 0
        self._sample()

    def _apply_scales(self, draw: DisturbanceDraw) -> None:
        model = self.model
        model.geom_friction[:, 0] *= draw.friction_scale
        for a, scale in zip(self.nominal.spec.actuators, draw.actuator_scales):
            i = model.actuator(a).id
            model.actuator_gainprm[i, :3] *= scale
            model.actuator_biasprm[i, :3] *= scale
        robot = model.body_rootid != 0  # bodies that hang from a free or planar root
        scales = np.where(robot, draw.mass_scales[: model.nbody], 1.0)
        model.body_mass[:] *= scales
        model.body_inertia[:] *= scales[:, None]
        data = mujoco.MjData(model)
        mujoco.mj_setConst(model, data)

    @property
    def time_s(self) -> float:
        return float(self.times[-1] - self.times[0])

    @property
    def finished(self) -> bool:
        return self.time_to_goal_s is not None or self.collided or self.tipped

    def true_pose(self) -> SE2:
        x, y, theta = self.poses[-1]
        return SE2(x, y, theta)

    def observe(self) -> SE2:
        """The pose an executor sees: the true one plus the draw's estimate noise."""
        pose = self.true_pose()
        d = None if self.draw is None else self.draw.disturbance
        if d is None or (d.pose_sigma_m == 0 and d.pose_sigma_theta_rad == 0):
            return pose
        rng = self.draw.rng
        return SE2(
            pose.x + rng.normal(0.0, d.pose_sigma_m),
            pose.y + rng.normal(0.0, d.pose_sigma_m),
            wrap_angle(pose.theta + rng.normal(0.0, d.pose_sigma_theta_rad)),
        )

    def run(self, params: np.ndarray, duration_s: float) -> None:
        """Apply one control's parameters for `duration_s` (one primitive)."""
        self.start(params, duration_s)
        self.advance(duration_s)

    def start(self, params: np.ndarray, primitive_s: float) -> None:
        """Start a primitive of `params` lasting `primitive_s`: the CPG's setpoints for all of
        it from the CPG's state now (so that running it in parts is running it whole), and the
        solver cache cleared, as the planner's rollout of a new edge starts with none."""
        sim = self.simulator
        cpg = self.cpg_state
        setpoints, cpg_ends = actuator_values(self.drive, sim, cpg, params, sim.steps(primitive_s))
        self._primitive = _Primitive(np.asarray(params), cpg, setpoints[0], cpg_ends[0])
        self.data.qacc_warmstart[:] = 0.0

    @property
    def cpg_state(self) -> np.ndarray:
        """The CPG's state now: where the running primitive has got to (its end state, or the
        state after the steps run when it is cut short)."""
        p = self._primitive
        if p is None:
            return self._cpg_at_start
        if p.steps_run == len(p.setpoints):
            return p.cpg_end
        _, cut = actuator_values(self.drive, self.simulator, p.cpg_start, p.params, p.steps_run)
        return cut[0]

    def advance(self, duration_s: float) -> None:
        """Run the next `duration_s` of the primitive started last."""
        model, data, sim, p = self.model, self.data, self.simulator, self._primitive
        n = sim.steps(duration_s)
        setpoints = p.setpoints[p.steps_run : p.steps_run + n]
        if len(setpoints) < n:
            raise ValueError(f"{duration_s} s is more than is left of the primitive")
        p.steps_run += n
        noise = self._control_noise(n)
        for k in range(n):
            ctrl = setpoints[k] if noise is None else self._noisy(setpoints[k], noise[k])
            data.ctrl[self._actuators] = ctrl
            self._push()
            mujoco.mj_step(model, data)
            self._step += 1
            if not self.collided and sim.touches_obstacle(data):
                self.collided, self.collision_time_s = True, float(data.time - self.times[0])
            if self._step % SAMPLE_EVERY_STEPS == 0:
                self._sample()
        self.tipped |= bool(data.xmat[self._body_ids[0]][8] < self.nominal.spec.stability.min_up_z)

    def _control_noise(self, n_steps: int) -> np.ndarray | None:
        if self.draw is None or self.draw.disturbance.control_noise == 0:
            return None
        sigma = self.draw.disturbance.control_noise * self._ctrl_span
        return self.draw.rng.normal(0.0, 1.0, (n_steps, len(self._actuators))) * sigma

    def _noisy(self, ctrl: np.ndarray, noise: np.ndarray) -> np.ndarray:
        out = ctrl + noise
        return np.where(self._ctrl_limited, np.clip(out, self._ctrl_lo, self._ctrl_hi), out)

    def _push(self) -> None:
        d = None if self.draw is None else self.draw.disturbance
        if d is None or d.push_rate_hz == 0 or d.push_force_per_kg_N == 0:
            return
        body = self._body_ids[0]
        if self._push_left_steps > 0:
            self._push_left_steps -= 1
            if self._push_left_steps == 0:
                self.data.xfrc_applied[body, :3] = 0.0
            return
        if self.draw.rng.random() < d.push_rate_hz * self.simulator.dt_s:
            angle = self.draw.rng.uniform(-np.pi, np.pi)
            force = d.push_force_per_kg_N * self._robot_mass_kg
            self.data.xfrc_applied[body, :3] = [force * np.cos(angle), force * np.sin(angle), 0]
            self._push_left_steps = max(1, self.simulator.steps(d.push_duration_s))

    def _sample(self) -> None:
        data = self.data
        state = np.empty(mujoco.mj_stateSize(self.model, STATE_SPEC))
        mujoco.mj_getState(self.model, data, state, STATE_SPEC)
        trace = self.simulator.trace_of_state(state)
        x, y = trace.reference_xy_m[0, 0]
        heading = float(trace.heading_rad[0, 0])
        if self.poses and self._travel_window:  # a rolling robot's heading: from its path
            recent = self.poses[-self._travel_window :]
            xy = np.array([p[:2] for p in recent] + [[x, y]])
            sample_dt_s = SAMPLE_EVERY_STEPS * self.simulator.dt_s
            heading = self.simulator.travel_heading_rad(xy, sample_dt_s)
        self.times.append(data.time)
        self.poses.append([x, y, heading])
        self.pos.append(data.xpos[self._body_ids].copy())
        self.quat.append(data.xquat[self._body_ids].copy())
        goal = self.scenario.goal
        if self.time_to_goal_s is None and not self.collided and goal.contains(x, y):
            self.time_to_goal_s = self.time_s

    def execution(self, executor: str = "open-loop", decisions=()) -> Execution:
        trajectory = np.array(self.poses)
        goal = self.scenario.goal
        distances = np.array([goal.distance_m(x, y) for x, y, _ in trajectory])
        return Execution(
            # as before closed loop: a run that touched an obstacle never counts as arriving
            reached_goal=self.time_to_goal_s is not None and not self.collided,
            collided=self.collided,
            tipped=self.tipped,
            final_distance_m=float(distances[-1]),
            min_distance_m=float(distances.min()),
            time_s=np.array(self.times) - self.times[0],
            trajectory=trajectory,
            body_names=self.bodies,
            body_pos=np.array(self.pos),
            body_quat=np.array(self.quat),
            time_to_goal_s=self.time_to_goal_s,
            collision_time_s=self.collision_time_s,
            executor=executor,
            decisions=tuple(decisions),
            draw=None if self.draw is None else self.draw.index,
        )


def execute_plan(world: PlanningWorld, plan: list[tuple[int, float]]) -> Execution:
    """Apply (control index, duration_s) segments of the world's controls in order from the
    scenario's start, in the nominal model (open-loop, undisturbed)."""
    run = RobotRun(world)
    controls = world.problem.controls.controls
    for control_index, duration_s in plan:
        if run.finished:
            break
        run.run(controls[control_index].params, duration_s)
    return run.execution()
