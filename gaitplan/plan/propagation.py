"""Edges: one control applied for one primitive (or a short one) from a parent, simulated or
expected.

`PhysicsPropagator` simulates the edge in MuJoCo from the parent's full simulator + CPG state,
exactly where the parent ended; MuJoCo's contacts decide collisions. `ExpectedPropagator`
composes the control's expected SE(2) transition onto the parent's pose and checks the arc
against the footprint (no physics, no state). Both answer `propagate(pose, state, control,
duration_s)`, `duration_s` None meaning the control set's primitive.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from gaitplan.errors import PlannerError
from gaitplan.evaluate.simulator import SAMPLE_STRIDE
from gaitplan.geometry import SE2, arc_points
from gaitplan.plan.controls import Control
from gaitplan.plan.drive import actuator_values
from gaitplan.plan.problem import PlanningProblem
from gaitplan.plan.world import PlanningWorld, SimState

PROPAGATIONS = ("physics", "expected")
# (parent, duration) pairs whose every-control CPG run `PhysicsPropagator` keeps (about 0.4 MB
# each for snake7's 1 s primitive)
DRIVE_CACHE_ENTRIES = 256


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
    # physics simulated: the physics state and pose after each of the propagator's
    # `checkpoint_steps` (where a closed-loop executor checks again within the primitive)
    checkpoints: tuple[tuple[np.ndarray, SE2], ...] = ()
    # how long (s) it stays valid from its start: `duration_s` when valid; else until the
    # failure's first sample (a collision's first touching step; 0 when it diverged)
    free_s: float | None = None


class Propagator(Protocol):
    def propagate(
        self, pose: SE2, state: SimState | None, control: Control, duration_s: float | None = None
    ) -> Edge: ...


class PhysicsPropagator:
    """Edges simulated in the world's MuJoCo model; counts what it simulated.

    With `drive_every_control` (the informed A*, which simulates several children of each
    parent), the first edge from a parent state runs the CPG for every control of the set at
    once and keeps the setpoints for the parent's other children: a batch of 15 rows costs
    about what two single rows do, and each row is bit-for-bit what a run of its own gives
    (`OscillatorCPG.run_each`), so plans do not change."""

    def __init__(
        self,
        world: PlanningWorld,
        drive_every_control: bool = False,
        checkpoint_steps: tuple[int, ...] = (),
    ) -> None:
        """`checkpoint_steps`: physics steps into a primitive (multiples of the trace's sample
        stride) after which each edge keeps its state and pose (`Edge.checkpoints`)."""
        self.world = world
        self.checkpoint_steps = checkpoint_steps
        self.n_propagations = 0
        self.sim_time_s = 0.0
        self.drive_every_control = drive_every_control
        # (id(parent), n_steps) -> (parent, setpoints (n_controls, n_steps, n_act), CPG ends
        # (n_controls, n_cpg))
        self._drives: OrderedDict[tuple[int, int], tuple[SimState, np.ndarray, np.ndarray]] = (
            OrderedDict()
        )

    def propagate(
        self, pose: SE2, state: SimState | None, control: Control, duration_s: float | None = None
    ) -> Edge:
        controls = self.world.problem.controls
        duration_s = controls.duration_s if duration_s is None else duration_s
        if not self.drive_every_control:
            return self.simulate(state, control.params, duration_s)
        values, cpg_ends = self._every_control_drive(state, self.world.simulator.steps(duration_s))
        i = control.index
        return self._simulate_batch(state, values[i : i + 1], cpg_ends[i : i + 1])[0]

    def _every_control_drive(self, parent: SimState, n_steps: int) -> tuple[np.ndarray, np.ndarray]:
        key = (id(parent), n_steps)
        entry = self._drives.get(key)
        if entry is not None and entry[0] is parent:
            self._drives.move_to_end(key)
            return entry[1], entry[2]
        world = self.world
        controls = world.problem.controls
        params = np.array([c.params for c in controls.controls])
        values, cpg_ends = actuator_values(
            controls.drive, world.simulator, parent.cpg, params, n_steps
        )
        self._drives[key] = (parent, values, cpg_ends)  # holds parent: its id stays its
        if len(self._drives) > DRIVE_CACHE_ENTRIES:
            self._drives.popitem(last=False)
        return values, cpg_ends

    def simulate(self, parent: SimState, params: np.ndarray, duration_s: float) -> Edge:
        """Apply `params` for `duration_s` from the full state `parent`."""
        sim = self.world.simulator
        drive = self.world.problem.controls.drive
        values, cpg_ends = actuator_values(drive, sim, parent.cpg, params, sim.steps(duration_s))
        return self._simulate_batch(parent, values, cpg_ends[:1])[0]

    def children(self, parent: SimState, indices: list[int]) -> list[Edge]:
        """The controls `indices` of the set, each applied for one primitive from `parent`,
        simulated in one batched rollout (what a closed-loop executor checks at a decision)."""
        world = self.world
        controls = world.problem.controls
        params = np.array([controls.controls[i].params for i in indices])
        n_steps = world.simulator.steps(controls.duration_s)
        values, cpg_ends = actuator_values(
            controls.drive, world.simulator, parent.cpg, params, n_steps
        )
        return self._simulate_batch(parent, values, cpg_ends)

    def run_on(self, edges: list[Edge], params: np.ndarray, n_steps: int) -> list[Edge]:
        """Each physics-simulated edge's control, the rows of `params` ``(B, n_params)``, run
        on from where the edge ended for `n_steps` (whole trace samples), in one batched
        rollout."""
        world = self.world
        drive, sim = world.problem.controls.drive, world.simulator
        runs = [
            actuator_values(drive, sim, e.end_state.cpg, p, n_steps) for e, p in zip(edges, params)
        ]
        values = np.concatenate([values for values, _ in runs])
        cpg_ends = np.concatenate([ends for _, ends in runs])
        parents = SimState(np.stack([e.end_state.physics for e in edges]), cpg_ends)
        return self._simulate_batch(parents, values, cpg_ends, (n_steps,))

    def simulate_values(
        self, parent: SimState, values: np.ndarray, cpg_end: np.ndarray, keep_steps: tuple[int, ...]
    ) -> Edge:
        """Roll the actuator values ``(n_steps, n_act)`` (the rest of a primitive) out from
        `parent`'s physics, keeping the states after `keep_steps` (the last is n_steps)."""
        return self._simulate_batch(parent, values[None], cpg_end[None, :], keep_steps)[0]

    def _simulate_batch(
        self,
        parent: SimState,
        values: np.ndarray,
        cpg_ends: np.ndarray,
        keep_steps: tuple[int, ...] | None = None,
    ) -> list[Edge]:
        """Roll the actuator values ``(B, n_steps, n_act)`` out from `parent`'s physics (one
        state, or one per row ``(B, nstate)``); one edge per row (`cpg_ends` ``(B, n_cpg)``),
        with the states after `keep_steps` (default: the propagator's checkpoints)."""
        world = self.world
        sim, problem = world.simulator, world.problem
        batch, n_steps = values.shape[:2]
        keep = self.checkpoint_steps if keep_steps is None else keep_steps
        if keep and keep[-1] != n_steps:
            raise ValueError(f"checkpoints {keep} must end at the rollout's {n_steps} steps")
        stride = SAMPLE_STRIDE
        trace, states = sim.rollout_actuators(parent.physics, values, stride, keep)
        physics = states[:, -1, :] if keep else states
        self.n_propagations += batch
        self.sim_time_s += batch * n_steps * sim.dt_s
        goal = problem.scenario.goal
        edges = []
        for b in range(batch):
            xy = trace.reference_xy_m[b]
            reason = None
            tipped = trace.up_z[b] < problem.robot.stability.min_up_z
            outside = [not problem.validity.inside_bounds(x, y) for x, y in xy]
            if trace.diverged[b]:
                reason = "diverged"
            elif trace.touched is not None and trace.touched[b]:
                reason = "collision"
            elif tipped.any():
                reason = "tipped"
            elif any(outside):
                reason = "out_of_bounds"
            free_steps = n_steps
            if reason == "diverged":
                free_steps = 0
            elif reason is not None:
                if trace.touch_step is not None:
                    free_steps = min(free_steps, int(trace.touch_step[b]))
                for failed in (tipped, np.array(outside)):
                    if failed.any():
                        free_steps = min(free_steps, int(np.argmax(failed)) * stride)
            reached = reason is None and bool(
                (np.hypot(xy[:, 0] - goal.x, xy[:, 1] - goal.y) <= goal.radius_m).any()
            )
            edges.append(
                Edge(
                    valid=reason is None,
                    reason=reason,
                    end_pose=SE2(xy[-1, 0], xy[-1, 1], trace.heading_rad[b, -1]),
                    end_state=SimState(physics[b], cpg_ends[b]),
                    path_xy_m=xy,
                    reached_goal=reached,
                    duration_s=n_steps * sim.dt_s,
                    free_s=free_steps * sim.dt_s,
                    checkpoints=tuple(
                        (
                            states[b, i],
                            SE2(
                                xy[k // stride, 0],
                                xy[k // stride, 1],
                                trace.heading_rad[b, k // stride],
                            ),
                        )
                        for i, k in enumerate(keep)
                    ),
                )
            )
        return edges


class ExpectedPropagator:
    """Edges composed from the controls' expected transitions; valid if the arc stays free."""

    def __init__(
        self,
        problem: PlanningProblem,
        world: PlanningWorld | None = None,
        motion: Callable[[Control], SE2] | None = None,
    ) -> None:
        """`world`: a search over expectations from that world's start (what a closed-loop
        re-plan runs in a fraction of a primitive); `motion`: each control's expected motion
        instead of the library's (an adapting executor's corrected expectations)."""
        self.world = world
        self.motion = motion
        if not problem.controls.has_expectations:
            raise PlannerError(
                f"expected propagation needs expected transitions; control set "
                f"{problem.controls.name!r} has none (use --propagation physics)"
            )
        self.problem = problem

    def propagate(
        self, pose: SE2, state: SimState | None, control: Control, duration_s: float | None = None
    ) -> Edge:
        controls = self.problem.controls
        duration_s = controls.duration_s if duration_s is None else duration_s
        if duration_s != controls.duration_s:  # a short primitive: its steady expectation
            delta = controls.expected_delta(control, control.index, duration_s)
        elif self.motion is None:
            delta = control.expected_delta
        else:
            delta = self.motion(control)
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
            duration_s=duration_s,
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
