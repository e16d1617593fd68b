"""What every executor shares: the planned run it starts from, what it prepares once per
scenario, the controller it makes per run, and the experience a closed-loop controller learns
from (the observed motion of each primitive it ran, fed to an adaptation model of
`gaitplan.plan.adapt`). The executors themselves are in `gaitplan.plan.executors` (the
registry, open loop, the policy) and `gaitplan.plan.replan`.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from gaitplan.errors import PlannerError
from gaitplan.geometry import SE2
from gaitplan.plan.adapt import ARCHIVE_ADAPTATIONS, Predictor, corrects_motions, make_correction
from gaitplan.plan.controls import ControlSet, with_archive_gaits
from gaitplan.plan.execute import Decision
from gaitplan.plan.scenario import Scenario
from gaitplan.plan.tree import Node
from gaitplan.plan.world import PlanningWorld

# a closed-loop run may take this many times the plan's (or the policy's) time, plus ten primitives
TIME_ALLOWANCE = 2.0
EXTRA_PRIMITIVES = 10
# threads of the batched rollouts that check a decision's candidate gaits (the machine's cores)
CHECK_THREADS = max(1, min(2, os.cpu_count() or 1))


class Controller(Protocol):
    def decide(self, observed: SE2, time_s: float) -> Decision:
        """The next gait from the observed pose and the run's time (s)."""
        ...


@dataclass
class PlannedRun:
    """What an executor starts from: the nominal world and the plan's nodes (root first; empty
    when the planner found none) and how the plan was made (for re-planning)."""

    world: PlanningWorld
    chain: list[Node]
    # a new plan from a world's start within a budget (s), optionally over other motions
    replan: Callable[..., list[Node] | None] | None = None
    adapt: str = "none"  # the adaptation model (`gaitplan.plan.adapt`)
    # the obstacles as they are (the world's are grown by `clearance_m`; None: the world's)
    executed: Scenario | None = None
    clearance_m: float = 0.0

    def margin_worlds(self) -> list[PlanningWorld]:
        """The nominal world with the obstacles grown by the clearance (the planner's), by half
        of it and as they are (one world without a clearance), each simulating a decision's
        candidate gaits on `CHECK_THREADS` threads."""
        if self.clearance_m == 0 or self.executed is None:
            return [PlanningWorld(self.world.problem, n_threads=CHECK_THREADS)]
        problem = dataclasses.replace(self.world.problem, scenario=self.executed)
        return [
            PlanningWorld(problem.with_clearance(f * self.clearance_m), n_threads=CHECK_THREADS)
            for f in (1.0, 0.5, 0.0)
        ]

    @property
    def duration_s(self) -> float:
        return self.chain[-1].g_s if self.chain else 0.0


@dataclass(frozen=True)
class Prepared:
    """An executor prepared for a scenario: a fresh controller per run, the run's time
    allowance (s), and the controls its decisions index (the library's, or more)."""

    make_controller: Callable[[], Controller]
    allowance_s: float
    controls: ControlSet


def pose_tuple(pose: SE2) -> tuple[float, float, float]:
    return (float(pose.x), float(pose.y), float(pose.theta))


def with_archive(planned: PlannedRun) -> PlannedRun:
    """`planned` with the builder's archive gaits added to the executor's choice, when its
    adaptation model draws on them (the plan's gaits keep their indices)."""
    if planned.adapt not in ARCHIVE_ADAPTATIONS:
        return planned
    from gaitplan.library.archive import load_archive

    world = planned.world
    controls = world.problem.controls
    if controls.archive_path is None:
        raise PlannerError(
            f"adapt {planned.adapt}: library {controls.name!r} has no archive beside it "
            f"(NAME.archive.json next to NAME.json; gaitplan library export-archive writes one)",
            parameter="adapt",
        )
    archive = load_archive(controls.archive_path, world.spec)
    extended = with_archive_gaits(controls, archive, world.spec)
    return dataclasses.replace(planned, world=world.with_controls(extended))


@dataclass
class Experience:
    """What a closed-loop controller learns from: the observed motion of each primitive it ran,
    fed to the adaptation model behind its `predictor`."""

    predictor: Predictor
    adapting: bool
    pose: SE2 | None = None
    control: int | None = None
    previous: int | None = None
    simulated: SE2 | None = None  # the running primitive's simulated motion (None: the library's)

    def update(self, observed: SE2) -> float | None:
        """Learn from the primitive that just ended; the error (m) of its corrected prediction."""
        if self.control is None:
            return None
        motion = self.pose.relative(observed)
        return self.predictor.learn(self.control, self.previous, motion, self.simulated)

    def ran(
        self, observed: SE2, control: int | None, previous: int | None, simulated: SE2 | None = None
    ) -> None:
        """A primitive of `control` starts at `observed` (its simulated motion, if known)."""
        self.pose, self.control, self.previous = observed, control, previous
        self.simulated = simulated

    def interrupted(self) -> None:
        """The running primitive was cut short: its motion is no primitive's to learn from."""
        self.control = None

    def expected_ends(self, observed: SE2, previous: int | None) -> tuple:
        """Every gait's corrected expected end pose from `observed` (for the recording)."""
        if not self.adapting:
            return ()
        n = len(self.predictor.from_rest)
        return tuple(
            pose_tuple(observed.compose(self.predictor.motion(k, previous))) for k in range(n)
        )


def experience_maker(planned: PlannedRun, sweeps: list) -> Callable[[], Experience]:
    controls, spec = planned.world.problem.controls, planned.world.spec
    low, high = np.asarray(spec.lower_bounds), np.asarray(spec.upper_bounds)
    unit = np.array([(c.params - low) / (high - low) for c in controls.controls])
    from_rest = [s.from_rest for s in sweeps]
    make_correction(planned.adapt, unit)  # an unknown name fails here, once

    def fresh() -> Experience:
        model = make_correction(planned.adapt, unit)
        return Experience(Predictor(controls, from_rest, model), corrects_motions(planned.adapt))

    return fresh


def primitive_duration_s(planned: PlannedRun) -> float:
    return planned.world.problem.controls.duration_s
