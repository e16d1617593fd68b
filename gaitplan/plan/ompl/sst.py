"""Stable Sparse RRT (Li, Littlefield & Bekris 2016) as a Python subclass of `ob.Planner`.

The 2.0.1 wheel binds `oc.SST` without a constructor, so this is the planner in Python, run by
`oc.SimpleSetup` like the C++ ones: `solve(ptc)` is overridden (nanobind dispatches it), and
every propagation goes through the same `oc.SpaceInformation.propagateWhileValid`, hence the
same propagator, validity checker and goal region as RRT. Overriding `getPlannerData` makes
the wheel abort ("Critical nanobind error"), so the tree is read with `tree_keys()` instead.

Per iteration: sample a pose (a share `goal_bias`, default 5 %, inside the goal disc);
*best-near* selection = among active nodes within `selection_radius` of it, the cheapest, else the nearest; *Monte-Carlo
propagation* of a random gait for one primitive; the new node survives only if it is the
cheapest so far in the witness disc (`pruning_radius`) it falls in, and then the witness's
previous representative turns inactive and inactive leaves are removed up the tree. Costs are
elapsed seconds; a node no cheaper than the best solution is dropped (branch and bound). The
planner is anytime: it runs until the termination condition and keeps the best path.
Distances are OMPL's SE(2) metric: ||Δxy|| + 0.5 |Δθ|.

Radii default to the scale of one primitive (`default_radii`): δ_s = 0.8 x the median expected
displacement, δ_bn = 2 δ_s, with δ_s capped at `MAX_PRUNING_RADIUS_M` so that a witness disc
is narrower than the gaps between the scenarios' obstacles (wider discs prune the only way
through); both were chosen by measuring plan lengths on the obstacle goals.
"""

from __future__ import annotations

import math

import numpy as np
from ompl import base as ob
from ompl import control as oc

from gaitplan.geometry import SE2, wrap_angle
from gaitplan.plan.controls import ControlSet
from gaitplan.plan.ompl.space import state_key, write_state
from gaitplan.plan.propagation_log import PropagationLog

GOAL_BIAS = 0.05
MAX_PRUNING_RADIUS_M = 0.3  # about half the 0.65 m gaps of the scenarios' obstacle ring


def se2_distance(poses: np.ndarray, pose: np.ndarray) -> np.ndarray:
    """OMPL's SE(2) distance from each row of `poses` ``(n, 3)`` to `pose` ``(3,)``."""
    d = poses - pose
    return np.hypot(d[:, 0], d[:, 1]) + 0.5 * np.abs(wrap_angle(d[:, 2]))


def default_radii(controls: ControlSet) -> tuple[float, float]:
    """(selection δ_bn, pruning δ_s) in metres from the control set's expected displacements."""
    steps = [
        math.hypot(c.transition.dx_m, c.transition.dy_m)
        for c in controls.controls
        if c.transition is not None
    ]
    pruning = min(0.8 * (float(np.median(steps)) if steps else 0.6), MAX_PRUNING_RADIUS_M)
    return 2.0 * pruning, pruning


class _Nodes:
    """Growable arrays of tree nodes: pose, cost, parent, key, liveness, child count."""

    def __init__(self, capacity: int = 1024) -> None:
        self.n = 0
        self.pose = np.zeros((capacity, 3))
        self.cost = np.zeros(capacity)
        self.parent = np.full(capacity, -1, dtype=int)
        self.key = np.zeros(capacity, dtype=int)
        self.active = np.zeros(capacity, dtype=bool)  # may be selected for expansion
        self.alive = np.zeros(capacity, dtype=bool)  # still in the tree
        self.children = np.zeros(capacity, dtype=int)

    def add(self, pose, cost: float, parent: int, key: int, active: bool) -> int:
        if self.n == len(self.cost):
            for name in ("pose", "cost", "parent", "key", "active", "alive", "children"):
                a = getattr(self, name)
                setattr(self, name, np.concatenate([a, np.zeros_like(a)]))
        i = self.n
        self.n += 1
        self.pose[i], self.cost[i], self.parent[i], self.key[i] = pose, cost, parent, key
        self.active[i], self.alive[i] = active, True
        if parent >= 0:
            self.children[parent] += 1
        return i


class SST(ob.Planner):
    """SST over the compound state of `gaitplan.plan.ompl.space` (SE(2) + key into the run's
    `PropagationLog`), gait-index controls."""

    def __init__(
        self,
        si,
        log: PropagationLog,
        rng: np.random.Generator,
        selection_radius: float | None = None,
        pruning_radius: float | None = None,
        goal_bias: float | None = None,
    ) -> None:
        super().__init__(si, "SST")
        self._log = log
        self._rng = rng
        self.goal_bias = GOAL_BIAS if goal_bias is None else goal_bias
        default_selection, default_pruning = default_radii(log.problem.controls)
        self.selection_radius = selection_radius or default_selection
        self.pruning_radius = pruning_radius or default_pruning
        self._nodes = _Nodes()
        self._best_path: list[int] = []  # keys root..goal of the best solution so far

    def tree_keys(self) -> list[int]:
        """Keys of the nodes alive in the tree, plus the best path (pruning may have hit it)."""
        nodes = self._nodes
        alive = nodes.key[: nodes.n][nodes.alive[: nodes.n]]
        return sorted(set(alive.tolist()) | set(self._best_path))

    def solve(self, ptc):
        si = self.getSpaceInformation()
        goal = self.getProblemDefinition().getGoal()
        log, rng, nodes = self._log, self._rng, self._nodes
        scenario, controls = log.problem.scenario, log.problem.controls
        bounds, disc = scenario.bounds, scenario.goal
        n_gaits, duration = len(controls), controls.duration_s
        start = self.getPlannerInputStates().nextStart()
        root = log.records[state_key(start)]
        nodes.add(root.pose.as_array(), 0.0, -1, root.key, True)
        witnesses = [root.pose.as_array()]
        reps = [0]
        best_cost = math.inf
        src, dst = si.allocState(), si.allocState()
        control = si.allocControl()

        while not ptc():
            if rng.random() < self.goal_bias:
                r, a = disc.radius_m * math.sqrt(rng.random()), rng.uniform(-math.pi, math.pi)
                target = np.array([disc.x + r * math.cos(a), disc.y + r * math.sin(a), 0.0])
                target[2] = rng.uniform(-math.pi, math.pi)
            else:
                target = np.array(
                    [
                        rng.uniform(bounds.xmin, bounds.xmax),
                        rng.uniform(bounds.ymin, bounds.ymax),
                        rng.uniform(-math.pi, math.pi),
                    ]
                )
            candidates = np.flatnonzero(nodes.active[: nodes.n])
            d = se2_distance(nodes.pose[candidates], target)
            near = candidates[d <= self.selection_radius]
            parent = (
                int(near[np.argmin(nodes.cost[near])])
                if len(near)
                else int(candidates[np.argmin(d)])
            )
            control[0] = rng.uniform(-0.5, n_gaits - 0.5)
            write_state(src, SE2.from_array(nodes.pose[parent]), int(nodes.key[parent]))
            if si.propagateWhileValid(src, control, 1, dst) < 1:
                continue
            cost = nodes.cost[parent] + duration
            if cost >= best_cost:
                continue
            rec = log.records[state_key(dst)]
            pose = rec.pose.as_array()
            wd = se2_distance(np.asarray(witnesses), pose)
            w = int(np.argmin(wd))
            if wd[w] > self.pruning_radius:
                witnesses.append(pose)
                reps.append(-1)
                w = len(reps) - 1
            old = reps[w]
            if old >= 0 and nodes.cost[old] <= cost:
                continue
            reached = goal.distanceGoal(dst) <= 0.0
            new = nodes.add(pose, cost, parent, rec.key, active=not reached)
            reps[w] = new
            if old >= 0:
                self._prune(old)
            if reached and cost < best_cost:
                best_cost = cost
                self._best_path = self._lineage_keys(new)

        if not self._best_path:
            return ob.PlannerStatus(ob.PlannerStatus.TIMEOUT)
        path = oc.PathControl(si)
        for i, key in enumerate(self._best_path):
            rec = log.records[key]
            state = si.allocState()
            write_state(state, rec.pose, key)
            if i == 0:
                path.append(state)
            else:
                control = si.allocControl()
                control[0] = float(rec.gait)
                path.append(state, control, duration)
        self.getProblemDefinition().addSolutionPath(path, False, 0.0, self.getName())
        return ob.PlannerStatus(ob.PlannerStatus.EXACT_SOLUTION)

    def _prune(self, i: int) -> None:
        """Deactivate node i; remove it and its inactive ancestors while they are leaves."""
        nodes = self._nodes
        nodes.active[i] = False
        while i >= 0 and nodes.alive[i] and not nodes.active[i] and nodes.children[i] == 0:
            nodes.alive[i] = False
            p = int(nodes.parent[i])
            if p >= 0:
                nodes.children[p] -= 1
            i = p

    def _lineage_keys(self, i: int) -> list[int]:
        keys = []
        while i >= 0:
            keys.append(int(self._nodes.key[i]))
            i = int(self._nodes.parent[i])
        return keys[::-1]
