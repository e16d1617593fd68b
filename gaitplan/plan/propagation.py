"""Edges: one control applied for one primitive from a parent, simulated or expected.

`PhysicsPropagator` simulates the edge in MuJoCo from the parent's full simulator + CPG state,
exactly where the parent ended; MuJoCo's contacts decide collisions. `ExpectedPropagator`
composes the control's expected SE(2) transition onto the parent's pose and checks the arc
against the footprint (no physics, no state). Both answer `propagate(pose, state, control)`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np

from gaitplan.errors import PlannerError
from gaitplan.geometry import SE2, arc_points
from gaitplan.plan.controls import Control
from gaitplan.plan.drive import actuator_values
from gaitplan.plan.problem import PlanningProblem
from gaitplan.plan.world import PlanningWorld, SimState

PROPAGATIONS = ("physics", "expected")


@dataclass(frozen=True)
class Edge:
    """One control application from a parent, whatever its outcome."""

    valid: bool
    reason: str | None  # collision | out_of_bounds | tipped | diverged
    end_pose: SE2
    end_state: SimState | None  # full simulator + CPG state at the end (physics only)
    path_xy_m: np.ndarray  # (n, 2) reference point (simulated every 20 ms, or the expected arc)
    reached_goal: bool
    duration_s: float


class Propagator(Protocol):
    def propagate(self, pose: SE2, state: SimState | None, control: Control) -> Edge: ...


class PhysicsPropagator:
    """Edges simulated in the world's MuJoCo model; counts what it simulated."""

    def __init__(self, world: PlanningWorld) -> None:
        self.world = world
        self.n_propagations = 0
        self.sim_time_s = 0.0

    def propagate(self, pose: SE2, state: SimState | None, control: Control) -> Edge:
        return self.simulate(state, control.params, self.world.problem.controls.duration_s)

    def simulate(self, parent: SimState, params: np.ndarray, duration_s: float) -> Edge:
        """Apply `params` for `duration_s` from the full state `parent`."""
        world = self.world
        sim, problem = world.simulator, world.problem
        n_steps = sim.steps(duration_s)
        values, cpg_end = actuator_values(problem.controls.drive, sim, parent.cpg, params, n_steps)
        trace, physics = sim.rollout_actuators(parent.physics, values)
        self.n_propagations += 1
        self.sim_time_s += n_steps * sim.dt_s
        xy = trace.reference_xy_m[0]
        reason = None
        if trace.diverged[0]:
            reason = "diverged"
        elif trace.touched is not None and trace.touched[0]:
            reason = "collision"
        elif (trace.up_z[0] < problem.robot.stability.min_up_z).any():
            reason = "tipped"
        elif not all(problem.validity.inside_bounds(x, y) for x, y in xy):
            reason = "out_of_bounds"
        goal = problem.scenario.goal
        reached = reason is None and bool(
            (np.hypot(xy[:, 0] - goal.x, xy[:, 1] - goal.y) <= goal.radius_m).any()
        )
        return Edge(
            valid=reason is None,
            reason=reason,
            end_pose=SE2(xy[-1, 0], xy[-1, 1], trace.heading_rad[0, -1]),
            end_state=SimState(physics[0], cpg_end),
            path_xy_m=xy,
            reached_goal=reached,
            duration_s=n_steps * sim.dt_s,
        )


class ExpectedPropagator:
    """Edges composed from the controls' expected transitions; valid if the arc stays free."""

    def __init__(self, problem: PlanningProblem) -> None:
        if not problem.controls.has_expectations:
            raise PlannerError(
                f"expected propagation needs expected transitions; control set "
                f"{problem.controls.name!r} has none (use --propagation physics)"
            )
        self.problem = problem

    def propagate(self, pose: SE2, state: SimState | None, control: Control) -> Edge:
        delta = control.expected_delta
        arc = arc_points(pose, delta)
        validity, goal = self.problem.validity, self.problem.scenario.goal
        free = all(validity.is_free(x, y) for x, y in arc)
        return Edge(
            valid=free,
            reason=None if free else "collision",
            end_pose=pose.compose(delta),
            end_state=None,
            path_xy_m=arc,
            reached_goal=free and any(goal.contains(x, y) for x, y in arc),
            duration_s=self.problem.controls.duration_s,
        )


def make_propagator(name: str, physics: PhysicsPropagator) -> Propagator:
    """`physics` itself or an expected propagator over the same problem, by name."""
    if name == "physics":
        return physics
    if name == "expected":
        return ExpectedPropagator(physics.world.problem)
    raise PlannerError(
        f"--propagation: unknown propagation {name!r}; expected one of {', '.join(PROPAGATIONS)}"
    )
