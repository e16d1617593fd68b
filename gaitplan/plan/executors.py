"""Executors by name: who decides, at every primitive boundary, which gait the robot runs next.

An executor sees only the observed pose (`RobotRun.observe`, with the disturbance's estimate
noise), never the simulator's state, and decides in wall-clock time that `Decision.latency_s`
records. What they share is in `gaitplan.plan.closed_loop`. `register_executor` adds one; each
entry prepares once per scenario (a policy is computed once, then every draw reuses it) and
makes a fresh controller per run.

- ``open-loop``: the plan's gaits in order, whatever happens (the thesis' execution).
- ``replan``: a model-predictive tracker of the plan that re-plans when lost
  (`gaitplan.plan.replan`).
- ``policy``: the lattice policy of `gaitplan.plan.policy` (value iteration once per scenario,
  one lookup per decision, body sweeps checked against the obstacles; with every sweep
  touching them, the clearest gait).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from gaitplan.errors import PlannerError
from gaitplan.geometry import SE2
from gaitplan.plan.adapt import ADAPTATIONS, IDENTIFYING_ADAPTATIONS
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
from gaitplan.plan.disturbance import DisturbanceDraw
from gaitplan.plan.execute import Decision, Execution, RobotRun
from gaitplan.plan.replan import prepare_replan
from gaitplan.plan.scenario import Scenario
from gaitplan.plan.world import PlanningWorld


@dataclass(frozen=True)
class ExecutorKind:
    name: str
    summary: str  # one line for the CLI's help and the README
    prepare: Callable[[PlannedRun], Prepared]  # once per scenario
    needs_plan: bool = True  # nothing to execute without the planner's plan
    # runs a plan's short primitives for their own length; False: decides once per
    # `primitive_duration_s`, so its plans use whole primitives only
    runs_short_primitives: bool = False
    # the adaptation models it takes (`gaitplan.plan.adapt`)
    adaptations: tuple[str, ...] = ("none",)

    def runs_with(self, requested: Sequence[str]) -> tuple[str, ...]:
        """The adaptation models it runs with when a benchmark asks for `requested`: those of
        them it takes. One that takes no adaptation (open loop) runs once, without."""
        if self.adaptations == ("none",):
            return ("none",)
        return tuple(a for a in requested if a in self.adaptations)


EXECUTORS: dict[str, ExecutorKind] = {}


def register_executor(kind: ExecutorKind) -> None:
    EXECUTORS[kind.name] = kind


def get_executor(name: str) -> ExecutorKind:
    kind = EXECUTORS.get(name)
    if kind is None:
        raise PlannerError(
            f"execute: unknown executor {name!r}; expected one of {', '.join(EXECUTORS)}",
            parameter="execute",
        )
    return kind


def executor_help() -> str:
    return "; ".join(f"{k.name}: {k.summary}" for k in EXECUTORS.values())


def run_executor(
    name: str,
    prepared: Prepared,
    world: PlanningWorld,
    draw: DisturbanceDraw | None,
    scenario: Scenario | None = None,
) -> Execution:
    """Execute one run in `scenario` (default: the planner's): the controller decides at every
    primitive boundary (and, when it asks, within a primitive) until the run is finished
    (goal, collision, tipped), the controller stops, or `allowance_s` has passed."""
    run = RobotRun(world, draw, scenario)
    controller = prepared.make_controller()
    controls = prepared.controls
    decisions = []
    while not run.finished and run.time_s < prepared.allowance_s - 1e-9:
        decision = controller.decide(run.observe(), run.time_s)
        decisions.append(decision)
        if decision.control is None:
            break
        if not decision.continued:
            primitive_s = decision.primitive_s or controls.duration_s
            run.start(controls.controls[decision.control].params, primitive_s)
        run.advance(decision.duration_s or controls.duration_s)
    return run.execution(name, decisions)


# ---------------------------------------------------------------- open loop


@dataclass
class _OpenLoop:
    segments: list[tuple[int, float]]  # the plan's (gait, duration s) in order
    k: int = 0

    def decide(self, observed: SE2, time_s: float) -> Decision:
        t0 = time.perf_counter()
        control, primitive_s = (
            self.segments[self.k] if self.k < len(self.segments) else (None, None)
        )
        self.k += 1
        latency = time.perf_counter() - t0
        return Decision(
            time_s, pose_tuple(observed), control, latency, duration_s=primitive_s,
            primitive_s=primitive_s,
        )  # fmt: skip


def _prepare_open_loop(planned: PlannedRun):
    if planned.adapt != "none":
        raise PlannerError(
            "adapt: open-loop does not decide anything; adapt with replan or policy",
            parameter="adapt",
        )
    segments = [(n.control, n.duration_s) for n in planned.chain[1:]]
    controls = planned.world.problem.controls
    return Prepared(lambda: _OpenLoop(list(segments)), planned.duration_s, controls)


# ---------------------------------------------------------------- policy


@dataclass
class _Policy:
    policy: object  # LatticePolicy
    experience: Experience
    previous: int | None = None

    def decide(self, observed: SE2, time_s: float) -> Decision:
        t0 = time.perf_counter()
        error_m = self.experience.update(observed)
        control, _ = self.policy.decide(observed, self.previous, self.experience.predictor)
        ends = self.experience.expected_ends(observed, self.previous)
        self.experience.ran(observed, control, self.previous)
        self.previous = control
        latency = time.perf_counter() - t0
        return Decision(time_s, pose_tuple(observed), control, latency, False, (), error_m, ends)


def _prepare_policy(planned: PlannedRun):
    from gaitplan.plan.policy import LatticePolicy

    planned = with_archive(planned)
    policy = LatticePolicy.build(planned.world)
    # the first decision's estimate: its first primitive from rest (SUPERball's roll backwards
    # first, whatever the gait), then V; V at the start pose alone assumes a running gait
    _, expected_s = policy.decide(planned.world.start_pose, None)
    if not math.isfinite(expected_s):
        expected_s = planned.duration_s
    allowance = TIME_ALLOWANCE * expected_s + EXTRA_PRIMITIVES * primitive_duration_s(planned)
    experience = experience_maker(planned, policy.sweeps)
    return Prepared(
        lambda: _Policy(policy, experience()), allowance, planned.world.problem.controls
    )


register_executor(
    ExecutorKind(
        "open-loop",
        "the plan's gaits in order (default)",
        _prepare_open_loop,
        runs_short_primitives=True,
    )  # fmt: skip
)
register_executor(
    ExecutorKind(
        "replan",
        "follow the plan, re-plan from the observed pose when off",
        prepare_replan,
        adaptations=ADAPTATIONS,
    )
)
register_executor(
    ExecutorKind(
        "policy",
        "value-iteration feedback policy over the library",
        _prepare_policy,
        False,
        adaptations=tuple(a for a in ADAPTATIONS if a not in IDENTIFYING_ADAPTATIONS),
    )
)
