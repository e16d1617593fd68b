"""``replan``: a model-predictive tracker of the plan that re-plans when lost.

Each decision moves the state it predicted for this moment (the nominal model's end state of
the gait it chose, with its pose; the start state at first) rigidly onto the observed pose and
simulates gaits from there for one primitive in the nominal model
(`PhysicsPropagator.children`); a gait counts as free only if it also has a way on: run on for
`WAY_ON_PRIMITIVES` of a primitive beyond it (with the plan's gait after it, when it is the
plan's), it stays free. It runs the plan's next gait while on track (within
`REPLAN_TOLERANCE_M` / `_RAD` of the planned pose) and that gait simulates free at the plan's
clearance or half of it (`PLAN_MARGIN_LEVELS`); else `PathTracker.choose` picks one among the
cylinders grown by the plan's clearance, then half of it, then as they are
(`PlannedRun.margin_worlds`); with none free, the gait that stays free longest if that lasts to
its first check (which cuts it short), else the clearest sweep. Lost (more than
`REPLAN_OFF_PATH_M` from the path, or no free gait), it re-plans from the observed pose over
the library's expectations within what is left of `DECISION_BUDGET` and runs the new plan if
its first gait simulates free. Within a primitive it checks again every
`CHECKS_PER_PRIMITIVE`-th of one (not a rolling robot: `primitive_check_steps`): observed where
its simulation said (`AS_PREDICTED_M` / `_RAD`), the running gait carries on; elsewhere it
carries on while the rest of its primitive, simulated from the observed pose, stays free (with
a way on) among the obstacles grown as when it was chosen or one margin narrower; else a new
decision starts a new primitive there. The robot runs a primitive in parts exactly as it would
run it whole (`RobotRun.start`, `RobotRun.advance`). Adapting with ``sysid``, it scores guesses
of the world's friction and gravity by each part it ran and simulates every check in the
likeliest (`gaitplan.plan.identify`).
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass, field

import numpy as np

from gaitplan.errors import PlannerError
from gaitplan.geometry import SE2, wrap_angle
from gaitplan.plan.adapt import IDENTIFYING_ADAPTATIONS
from gaitplan.plan.closed_loop import (
    EXTRA_PRIMITIVES,
    TIME_ALLOWANCE,
    Experience,
    PlannedRun,
    Prepared,
    experience_maker,
    pose_tuple,
    primitive_duration_s,
    with_archive,
)
from gaitplan.plan.drive import actuator_values
from gaitplan.plan.execute import SAMPLE_EVERY_STEPS, Decision
from gaitplan.plan.identify import PhysicsIdentifier, physics_guesses, settled_start
from gaitplan.plan.propagation import Edge, PhysicsPropagator
from gaitplan.plan.tracking import PathTracker
from gaitplan.plan.tree import Node
from gaitplan.plan.world import PlanningWorld, SimState
from gaitplan.robots.spec import HeadingKind

REPLAN_TOLERANCE_M = 0.1
REPLAN_TOLERANCE_RAD = 0.15
# off the path by more than this (or with no free gait), the tracker alone is not trusted: re-plan
REPLAN_OFF_PATH_M = 0.3
DECISION_BUDGET = 0.15  # of a primitive: a decision's time, physics checks and re-plan together
# within a primitive, `replan` checks this often that the running gait's rest stays free
CHECKS_PER_PRIMITIVE = 4
# ... unless it observes the robot within this of where its simulation said (undisturbed)
AS_PREDICTED_M = 0.002
AS_PREDICTED_RAD = 0.002
# a gait counts as free at a margin when its primitive, and its own gait run on for this share
# of a primitive beyond it, simulate free: it does not end where running on collides at once
WAY_ON_PRIMITIVES = 0.25
# on track, the plan's gait runs while it simulates free at the plan's clearance or half of it;
# a running gait carries on while its rest is free one margin narrower than it was chosen at
# (an estimate noise of 1 cm / 1 deg alone made tight plans look blocked at their own margin)
PLAN_MARGIN_LEVELS = 2


@dataclass
class _Running:
    """The primitive a `replan` controller runs: its gait, the margin level at which it was
    found free, the CPG state it started from, its setpoints ``(n_steps, n_act)`` and CPG end
    state, the steps run (to the end of the part now running), and the predicted physics state
    and pose after each check step still ahead (from its latest simulation)."""

    control: int
    level: int
    cpg_start: np.ndarray
    values: np.ndarray
    cpg_end: np.ndarray
    steps_run: int = 0
    ahead: dict[int, tuple[np.ndarray, SE2]] = field(default_factory=dict)
    free: bool = True  # its latest simulation stays free to the primitive's end

    def expect(self, edge: Edge, from_step: int, check_steps: tuple[int, ...]) -> None:
        """Predict from `edge`, simulated from step `from_step` to the primitive's end."""
        later = [k for k in check_steps if k > from_step]
        self.ahead = dict(zip(later, edge.checkpoints))
        self.free = edge.valid

    def cpg_at(self, world: PlanningWorld, steps: int) -> np.ndarray:
        """The CPG's state after `steps` of the primitive (what the robot's CPG has then)."""
        controls = world.problem.controls
        params = controls.controls[self.control].params
        _, ends = actuator_values(controls.drive, world.simulator, self.cpg_start, params, steps)
        return ends[0]


@dataclass
class _Replan:
    planned: PlannedRun
    budget_s: float
    sweeps: list
    experience: Experience
    # the physics steps into a primitive after which a running gait is checked again; the
    # last is the primitive's end
    check_steps: tuple[int, ...]
    chain: list[Node] = field(default_factory=list)
    step: int = 0  # edges of `chain` run so far
    previous: int | None = None
    tracker: PathTracker | None = None
    physics: list[PhysicsPropagator] = field(default_factory=list)  # by margin, widest first
    # the nominal model's state where the next decision starts (the end of the primitive that
    # ran, or where it was cut short), as simulated: moved onto the observed pose there
    predicted: SimState | None = None
    predicted_pose: SE2 | None = None  # its pose, as the simulation's path read it
    running: _Running | None = None  # the primitive now running
    # identifying the physics (``sysid``): `physics` of every guess (the nominal one first),
    # the guesses' likelihoods and states, and the observed pose and step of the running
    # primitive where its part now running started
    guessed: list[list[PhysicsPropagator]] = field(default_factory=list)
    identifier: PhysicsIdentifier | None = None
    part_start: tuple[SE2, int] | None = None

    def __post_init__(self) -> None:
        self._follow(self.planned.chain)

    def _follow(self, chain: list[Node]) -> None:
        self.chain, self.step = chain, 0
        waypoints = np.array([n.pose.as_array() for n in chain])
        self.tracker = PathTracker(self.planned.world, self.sweeps, waypoints)

    def decide(self, observed: SE2, time_s: float) -> Decision:
        t0 = time.perf_counter()
        running = self.running
        if self.identifier is not None and running is not None:
            self._identify(running, observed)
        if running is not None and running.steps_run < self.check_steps[-1]:
            if self._carries_on(running, observed):
                return self._next_part(running, observed, time_s, t0, continued=True)
            self.experience.interrupted()
        start = self._start(observed)
        error_m = self.experience.update(observed)
        expected = self.chain[self.step].pose
        off_m = math.hypot(observed.x - expected.x, observed.y - expected.y)
        off_rad = abs(wrap_angle(observed.theta - expected.theta))
        on_track = off_m <= REPLAN_TOLERANCE_M and off_rad <= REPLAN_TOLERANCE_RAD
        replanned, waypoints = False, ()
        done: dict[tuple[int, int, int | None], Edge] = {}  # (control, level, run-on) -> edge
        simulated: dict[int, tuple[Edge, int]] = {}  # each control's edge, level last asked for

        def simulate(controls: list[int], level: int = 0, then: int | None = None) -> list[Edge]:
            """The controls' edges from here at margin `level`, each run on with gait `then`
            (None: its own; `_with_way_on`), each simulated once per decision (a batch row is
            what the row alone gives)."""
            missing = [k for k in controls if (k, level, then) not in done]
            if missing:
                edges = self.physics[level].children(start.start_state, missing)
                ons = missing if then is None else [then] * len(missing)
                edges = self._with_way_on(edges, ons, level)
                done.update(zip(((k, level, then) for k in missing), edges))
            edges = [done[(k, level, then)] for k in controls]
            simulated.update((k, (e, level)) for k, e in zip(controls, edges))
            return edges

        def check(control: int) -> tuple[Edge, int]:
            return simulated.get(control) or (simulate([control])[0], 0)

        def free_for_the_plan(control: int) -> bool:
            """The plan's next gait, run on with the one after it, free at the plan's
            clearance or half of it."""
            after = self.step + 2
            then = self.chain[after].control if after < len(self.chain) else None
            levels = range(min(PLAN_MARGIN_LEVELS, len(self.physics)))
            return any(simulate([control], level, then)[0].valid for level in levels)

        planned = self.chain[self.step + 1].control if self.step < len(self.chain) - 1 else None
        if on_track and planned is not None and free_for_the_plan(planned):
            self.step += 1
            control = planned
        else:  # the gait that steers back onto the path, unless a re-plan fits the budget
            control = self.tracker.choose(
                observed,
                self.previous,
                self.experience.predictor,
                simulate,
                len(self.physics),
                lambda: time.perf_counter() - t0 > self.budget_s,
                self._first_check_s,
            )
            self.step = min(self.tracker.index + 1, len(self.chain) - 1)
            nearest = self.chain[self.tracker.index].pose
            lost = self.tracker.stuck or (
                math.hypot(observed.x - nearest.x, observed.y - nearest.y) > REPLAN_OFF_PATH_M
            )
            budget_s = self.budget_s - (time.perf_counter() - t0)
            chain = self._replan(start, budget_s) if lost else None
            first = chain[1].control if chain is not None and len(chain) > 1 else None
            if first is not None and check(first)[0].valid:
                self._follow(chain)
                self.step = 1
                control = first
                replanned, waypoints = True, tuple(pose_tuple(n.pose) for n in chain)
        edge, level = check(control)
        params = self.planned.world.problem.controls.controls[control].params
        sim = self.planned.world.simulator
        values, cpg_ends = actuator_values(
            self.planned.world.problem.controls.drive,
            sim,
            start.start_state.cpg,
            params,
            self.check_steps[-1],
        )
        running = _Running(control, level, start.start_state.cpg, values[0], cpg_ends[0])
        running.expect(edge, 0, self.check_steps)
        self.running = running
        ends = self.experience.expected_ends(observed, self.previous)
        self.experience.ran(observed, control, self.previous, observed.relative(edge.end_pose))
        self.previous = control
        return self._next_part(
            running,
            observed,
            time_s,
            t0,
            replanned=replanned,
            waypoints=waypoints,
            error_m=error_m,
            ends=ends,
        )

    def _identify(self, running: _Running, observed: SE2) -> None:
        """Score the physics guesses still plausible by the part of a primitive that just ran
        (to a check or the primitive's end): each re-simulated from its own state, moved onto
        the observed pose where the part started, with the setpoints the part ran, in one
        batched rollout over their models. Then gaits are checked in the likeliest guess,
        from its state."""
        ident = self.identifier
        start_pose, from_step = self.part_start
        guesses = [int(k) for k in np.flatnonzero(ident.plausible)]
        worlds = [self.guessed[k][0].world for k in guesses]
        parents = np.stack(
            [
                w.simulator.placed_at(ident.states[k], start_pose, current=ident.poses[k])
                for k, w in zip(guesses, worlds)
            ]
        )
        values = running.values[from_step : running.steps_run]
        trace, states = worlds[0].simulator.rollout_actuators(
            parents,
            np.broadcast_to(values, (len(guesses), *values.shape)),
            SAMPLE_EVERY_STEPS,
            models=[w.model for w in worlds],
        )
        ends = [
            (states[b], SE2(*trace.reference_xy_m[b, -1], trace.heading_rad[b, -1]))
            for b in range(len(guesses))
        ]
        motions = [start_pose.relative(pose) for _, pose in ends]
        with_heading = self.planned.world.spec.heading_kind is not HeadingKind.TRAVEL_DIRECTION
        share = len(values) / self.check_steps[-1]
        ident.observe(guesses, motions, ends, start_pose.relative(observed), with_heading, share)
        best = ident.best
        self.physics = self.guessed[best]
        if running.steps_run == self.check_steps[-1]:  # the next decision starts from here
            self.predicted = SimState(ident.states[best], self.predicted.cpg)
            self.predicted_pose = ident.poses[best]

    def _with_way_on(self, edges: list[Edge], then: list[int], level: int) -> list[Edge]:
        """`edges` (simulated at margin `level`) with a free one that does not reach the goal
        counted free only if gait `then[k]`, run on from its end for `WAY_ON_PRIMITIVES` of
        a primitive, stays free too (one batched rollout); else it stays free for its
        primitive and what of the run-on was free."""
        free = [k for k, e in enumerate(edges) if e.valid and not e.reached_goal]
        if not free:
            return edges
        controls = self.planned.world.problem.controls
        params = np.array([controls.controls[then[k]].params for k in free])
        steps = way_on_steps(self.planned.world)
        ons = self.physics[level].run_on([edges[k] for k in free], params, steps)
        out = list(edges)
        for k, on in zip(free, ons):
            if not on.valid:
                e = edges[k]
                out[k] = dataclasses.replace(
                    e, valid=False, reason=on.reason, free_s=e.duration_s + (on.free_s or 0.0)
                )
        return out

    @property
    def _first_check_s(self) -> float | None:
        """When a gait chosen now is first checked again (None: only at its primitive's end)."""
        if len(self.check_steps) < 2:
            return None
        return self.check_steps[0] * self.planned.world.simulator.dt_s

    def _carries_on(self, running: _Running, observed: SE2) -> bool:
        """Within a primitive: whether the running gait carries on. Observed where its
        simulation said, it does if that simulation stays free (the one to trust; a gait
        chosen free only up to this check does not); elsewhere, the rest of
        its primitive is simulated from the observed pose (its predicted state moved there)
        and must stay free among the obstacles grown as when it was chosen or one margin
        narrower, with a way on at the narrower one (`_with_way_on`). Cut short, the next
        decision starts from the predicted state here."""
        state, pose = running.ahead[running.steps_run]
        if (
            running.free
            and math.hypot(observed.x - pose.x, observed.y - pose.y) <= AS_PREDICTED_M
            and abs(wrap_angle(observed.theta - pose.theta)) <= AS_PREDICTED_RAD
        ):
            return True
        world = self.planned.world
        cpg = running.cpg_at(world, running.steps_run)
        if self.identifier is not None:  # the likeliest guess's state here
            best = self.identifier.best
            state, pose = self.identifier.states[best], self.identifier.poses[best]
        placed = world.simulator.placed_at(state, observed, current=pose)
        later = tuple(k - running.steps_run for k in self.check_steps if k > running.steps_run)
        narrower = min(running.level + 1, len(self.physics) - 1)
        for level in sorted({running.level, narrower}):
            rest = self.physics[level].simulate_values(
                SimState(placed, cpg), running.values[running.steps_run :], running.cpg_end, later
            )
            if rest.valid:
                break
        if rest.valid:
            rest = self._with_way_on([rest], [running.control], narrower)[0]
        if rest.valid:
            running.expect(rest, running.steps_run, self.check_steps)
            return True
        self.running = None
        self.predicted, self.predicted_pose = SimState(state, cpg), pose
        return False

    def _next_part(
        self,
        running: _Running,
        observed: SE2,
        time_s: float,
        t0: float,
        continued: bool = False,
        **recorded,
    ) -> Decision:
        """Run the running gait to its next check: the decision, and the predicted state
        there when that is the primitive's end."""
        steps = next(k for k in self.check_steps if k > running.steps_run) - running.steps_run
        self.part_start = (observed, running.steps_run)
        running.steps_run += steps
        if running.steps_run == self.check_steps[-1]:
            state, pose = running.ahead[running.steps_run]
            self.predicted, self.predicted_pose = SimState(state, running.cpg_end), pose
        return Decision(
            time_s,
            pose_tuple(observed),
            running.control,
            time.perf_counter() - t0,
            recorded.get("replanned", False),
            recorded.get("waypoints", ()),
            recorded.get("error_m"),
            recorded.get("ends", ()),
            steps * self.planned.world.simulator.dt_s,
            continued,
            physics=None if self.identifier is None else self.identifier.likeliest.name,
        )

    def _start(self, observed: SE2) -> PlanningWorld:
        """The nominal world started from the observed pose: the state the controller predicted
        for this moment (the start state at first) moved rigidly onto it. Its CPG state is the
        controller's own: the oscillators run open-loop on the gaits chosen, so the simulation
        that predicted the state ran them exactly as the robot does."""
        world = self.planned.world
        if self.predicted is None:
            state, pose = world.start_state, world.start_pose
        else:
            state, pose = self.predicted, self.predicted_pose
        physics = world.simulator.placed_at(state.physics, observed, current=pose)
        return world.starting_at(SimState(physics, state.cpg), observed)

    def _replan(self, start: PlanningWorld, budget_s: float) -> list[Node] | None:
        """A new plan from `start` over the library's expectations, corrected by what the run
        has learnt when adapting."""
        if budget_s <= 0:
            return None
        if not self.experience.adapting:  # also when identifying: the library's motions
            return self.planned.replan(start, budget_s)
        predictor = self.experience.predictor
        return self.planned.replan(start, budget_s, lambda c: predictor.motion(c.index, c.index))


def prepare_replan(planned: PlannedRun):
    if planned.replan is None:
        raise PlannerError(
            "execute: replan needs a planner that can start from any state (an A*)",
            parameter="execute",
        )
    planned = with_archive(planned)
    from gaitplan.plan.sweep import body_sweeps

    budget = DECISION_BUDGET * planned.world.problem.controls.duration_s
    allowance = TIME_ALLOWANCE * planned.duration_s + EXTRA_PRIMITIVES * primitive_duration_s(
        planned
    )
    sweeps = body_sweeps(planned.world)
    experience = experience_maker(planned, sweeps)
    check_steps = primitive_check_steps(planned.world)
    margins = planned.margin_worlds()
    physics = [PhysicsPropagator(w, checkpoint_steps=check_steps) for w in margins]
    guesses, guessed = (), []
    if planned.adapt in IDENTIFYING_ADAPTATIONS:
        guesses = physics_guesses(planned.world.scenario.world.gravity_m_s2)
        guessed = [physics] + [
            [PhysicsPropagator(g.world(w), checkpoint_steps=check_steps) for w in margins]
            for g in guesses[1:]
        ]

    starts = [settled_start(g[0].world) for g in guessed]  # each guess's own rest

    def identifier() -> PhysicsIdentifier | None:
        if not guesses:
            return None
        return PhysicsIdentifier(guesses, [s for s, _ in starts], [p for _, p in starts])

    def controller() -> _Replan:
        return _Replan(
            planned,
            budget,
            sweeps,
            experience(),
            check_steps,
            physics=physics,
            guessed=guessed,
            identifier=identifier(),
        )

    return Prepared(controller, allowance, planned.world.problem.controls)


def _samples_per_primitive(world: PlanningWorld) -> int:
    """A primitive's length in samples of the rollouts' trace (`SAMPLE_EVERY_STEPS` steps)."""
    return world.simulator.steps(world.problem.controls.duration_s) // SAMPLE_EVERY_STEPS


def way_on_steps(world: PlanningWorld) -> int:
    """`WAY_ON_PRIMITIVES` of a primitive in physics steps, in whole samples of the trace."""
    samples = _samples_per_primitive(world)
    return max(1, round(WAY_ON_PRIMITIVES * samples)) * SAMPLE_EVERY_STEPS


def primitive_check_steps(world: PlanningWorld) -> tuple[int, ...]:
    """The primitive cut into `CHECKS_PER_PRIMITIVE` parts of whole samples of the rollouts'
    trace (`SAMPLE_EVERY_STEPS` physics steps): the physics steps at which each part ends.

    A robot whose heading is its direction of travel (SUPERball) keeps one part: a simulation of
    part of a primitive reads that heading from a path too short to match the executed robot's
    (which has the path before it), so its re-posed checks turned the state and cut an
    undisturbed plan short (goal2 collided at 25.5 s of 34.2). Checked four times with its
    state moved onto the observed position but not turned, it ran that plan exactly but
    reached goal2 at `moderate` in 0 of 20 draws, against 1 of 20 (robustness README, round 6)."""
    samples = _samples_per_primitive(world)
    checks = 1 if world.spec.heading_kind is HeadingKind.TRAVEL_DIRECTION else CHECKS_PER_PRIMITIVE
    ends = sorted({round(k * samples / checks) for k in range(1, checks + 1)})
    return tuple(e * SAMPLE_EVERY_STEPS for e in ends if e > 0)
