"""Every propagation of a sampling-based planner run, in order, indexed by key.

OMPL states cannot hold Python objects, so a state carries a key into this log: every
propagation appends a record (parent key, gait, pose, full `SimState`, path, validity,
reached-goal) and the new state gets the record's key. Keys grow by one per propagation, so they
are also the creation order of tree vertices.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gaitplan.geometry import SE2
from gaitplan.plan.problem import PlanningProblem
from gaitplan.plan.propagation import Propagator
from gaitplan.plan.search import Progress
from gaitplan.plan.world import SimState


@dataclass
class PropagationRecord:
    """One propagation: the edge parent -> this key, whatever its outcome (key 0: the start)."""

    key: int
    parent: int | None
    gait: int | None
    g_s: float
    pose: SE2
    state: SimState | None  # full simulator + CPG state at the end (physics only)
    path_xy_m: np.ndarray | None  # (n, 2) simulated path, or the expected arc
    valid: bool = True
    reason: str | None = None
    reached_goal: bool = False


class PropagationLog:
    """The records behind the keys, and the one place a sampling-based run propagates edges."""

    def __init__(
        self,
        problem: PlanningProblem,
        propagator: Propagator,
        start_pose: SE2,
        start_state: SimState,
        progress: Progress | None = None,
    ) -> None:
        self.problem = problem
        self.propagator = propagator
        self.progress = progress
        goal = problem.scenario.goal
        root = PropagationRecord(0, None, None, 0.0, start_pose, start_state, None, True, None)
        root.reached_goal = goal.contains(start_pose.x, start_pose.y)
        self.records = [root]
        self.best_distance_m = goal.distance_m(start_pose.x, start_pose.y)

    @property
    def n_propagations(self) -> int:
        return len(self.records) - 1

    def record(self, key: int) -> PropagationRecord | None:
        """The record behind `key`; None for a key no propagation made (a sampled state)."""
        return self.records[key] if 0 <= key < len(self.records) else None

    def propagate(self, parent_key: int, gait: int) -> PropagationRecord:
        """Apply `gait` for one primitive from record `parent_key`; append and return the record."""
        parent = self.records[parent_key]
        controls = self.problem.controls
        edge = self.propagator.propagate(parent.pose, parent.state, controls.controls[gait])
        rec = PropagationRecord(
            len(self.records),
            parent_key,
            gait,
            parent.g_s + edge.duration_s,
            edge.end_pose,
            edge.end_state,
            edge.path_xy_m,
            edge.valid,
            edge.reason,
            edge.reached_goal,
        )
        self.records.append(rec)
        if rec.valid:
            goal = self.problem.scenario.goal
            self.best_distance_m = min(
                self.best_distance_m, goal.distance_m(rec.pose.x, rec.pose.y)
            )
        if self.progress is not None:
            self.progress(self.n_propagations, self.best_distance_m)
        return rec
