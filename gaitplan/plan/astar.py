"""A* over gait sequences with physics in the loop (thesis §5.2).

`astar` (informed): children get the control set's expected SE(2) transition — with a switch
table (library schema 2, `pairwise`), the pair expectation of the child's gait right after its
parent's when the two differ (`ControlSet.expected_delta`), the root's children from rest the
table's from-rest row when it has one (schema 3); a re-plan's root and same-gait children get
the steady one — and are ranked by
f = g + h (g elapsed seconds, h = a lower bound of the distance to the goal disc / top expected
speed; the bound is `gaitplan.plan.heuristic`'s, obstacle-aware `grid` by default). An edge is
simulated only when its node is popped; the simulated pose replaces the expected one and the node
goes back into the queue if its f grew. `astar-plain` simulates every child when generated — the
only option for control sets without expectations. Duplicates are pruned on an SE(2) grid.
With `short_primitives` (a version-4 library), each gait is also a child for each of its short
durations (`ControlSet.durations_for`; g grows by the edge's duration, a short child's
expectation is its steady one): a fast gait can stop short of an obstacle or the goal.

Weighted A*: f = g + w·h with w = `DEFAULT_HEURISTIC_WEIGHTS[heuristic]` unless told otherwise
(`DEFAULT_HEURISTIC_WEIGHT`, 1.5, for the euclidean heuristic). Expected
transitions are steady-state averages and so optimistic right after a gait switch; with w = 1
(textbook A*) the informed search validates nearly every sibling before expanding. The study
behind the default is in the astar-weight results.
"""

from __future__ import annotations

import heapq
import itertools
import math
import time
from dataclasses import dataclass

from gaitplan.errors import PlannerError
from gaitplan.geometry import SE2
from gaitplan.plan.heuristic import (
    DEFAULT_HEURISTIC,
    DEFAULT_HEURISTIC_WEIGHTS,
    goal_distance_bound,
)
from gaitplan.plan.propagation import PhysicsPropagator
from gaitplan.plan.search import Progress, SearchOutcome
from gaitplan.plan.tree import Node, SearchTree

DEFAULT_HEURISTIC_WEIGHT = DEFAULT_HEURISTIC_WEIGHTS["euclidean"]


@dataclass(frozen=True)
class GridSpec:
    """Duplicate-pruning resolution: cell size in metres and heading bins."""

    cell_m: float = 0.2
    heading_bins: int = 12

    def key(self, pose: SE2) -> tuple[int, int, int]:
        b = (
            int(math.floor((pose.theta + math.pi) / (2 * math.pi) * self.heading_bins))
            % self.heading_bins
        )
        return (math.floor(pose.x / self.cell_m), math.floor(pose.y / self.cell_m), b)


def run_astar(
    physics: PhysicsPropagator,
    *,
    informed: bool = True,
    time_limit_s: float,
    max_expansions: int | None = None,
    grid: GridSpec = GridSpec(),
    progress: Progress | None = None,
    heuristic_weight: float | None = None,
    heuristic: str = DEFAULT_HEURISTIC,
    pairwise: bool = True,
    short_primitives: bool = True,
) -> SearchOutcome:
    """Search from the world's start state; every simulated edge goes through `physics`.

    `heuristic` names the distance bound (`gaitplan.plan.heuristic.HEURISTICS`); it is built
    once here, before the search starts; `heuristic_weight` defaults to the heuristic's own.
    `pairwise` uses the control set's switch table when it has one (False: steady only);
    `short_primitives` expands its short primitives too when it has them."""
    world = physics.world
    problem = world.problem
    controls = problem.controls
    if informed and not controls.has_expectations:
        raise PlannerError(
            f"planner astar needs expected transitions; control set {controls.name!r} has none "
            f"(use astar-plain)"
        )
    goal = problem.scenario.goal
    speed = controls.top_speed_m_s
    t0 = time.perf_counter()
    distance_bound_m = goal_distance_bound(problem, heuristic)
    if heuristic_weight is None:
        heuristic_weight = DEFAULT_HEURISTIC_WEIGHTS[heuristic]

    def h(pose: SE2) -> float:
        return heuristic_weight * distance_bound_m(pose.x, pose.y) / speed

    tree = SearchTree()
    root = tree.add(
        parent=None, control=None, g_s=0.0, pose=world.start_pose, state=world.start_state
    )
    root.f_s = h(root.pose)
    if goal.contains(root.pose.x, root.pose.y):
        root.reached_goal = True
        return SearchOutcome("solved", tree, root, 0, time.perf_counter() - t0)
    children = [
        (control, duration_s)
        for control in controls.controls
        for duration_s in (
            controls.durations_for(control) if short_primitives else (controls.duration_s,)
        )
    ]
    counter = itertools.count()
    heap: list[tuple[float, int, int]] = [(root.f_s, next(counter), root.id)]
    closed: set[tuple[int, int, int]] = set()
    expanded = 0
    best = goal.distance_m(root.pose.x, root.pose.y)

    def validate(node: Node) -> bool:
        parent = tree.nodes[node.parent]
        control = controls.controls[node.control]
        edge = physics.propagate(parent.pose, parent.state, control, node.duration_s)
        node.path_xy_m = edge.path_xy_m
        if not edge.valid:
            node.invalid_reason = edge.reason
            return False
        node.state, node.pose, node.reached_goal = edge.end_state, edge.end_pose, edge.reached_goal
        node.f_s = node.g_s + h(node.pose)
        return True

    while heap:
        if time.perf_counter() - t0 > time_limit_s or (
            max_expansions is not None and expanded >= max_expansions
        ):
            return SearchOutcome("timeout", tree, None, expanded, time.perf_counter() - t0)
        f, _, node_id = heapq.heappop(heap)
        node = tree.nodes[node_id]
        if not node.validated:
            if not validate(node):
                continue
            if node.reached_goal:
                return SearchOutcome("solved", tree, node, expanded, time.perf_counter() - t0)
            if node.f_s > f + 1e-9:
                heapq.heappush(heap, (node.f_s, next(counter), node.id))
                continue
        cell = grid.key(node.pose)
        if cell in closed:
            continue
        closed.add(cell)
        node.expansion_index = expanded
        expanded += 1
        best = min(best, goal.distance_m(node.pose.x, node.pose.y))
        if progress is not None:
            progress(expanded, best)
        for control, duration_s in children:
            g = node.g_s + duration_s
            if informed:
                after = _after(node, control, pairwise, world)
                delta = controls.expected_delta(control, after, duration_s)
                pose = node.pose.compose(delta)
                if not problem.validity.inside_bounds(pose.x, pose.y) or grid.key(pose) in closed:
                    continue
                child = tree.add(
                    parent=node.id, control=control.index, g_s=g, pose=pose, duration_s=duration_s
                )
                child.f_s = g + h(pose)
            else:
                child = tree.add(
                    parent=node.id,
                    control=control.index,
                    g_s=g,
                    pose=node.pose,
                    duration_s=duration_s,
                )
                if not validate(child):
                    continue
                if child.reached_goal:
                    return SearchOutcome("solved", tree, child, expanded, time.perf_counter() - t0)
                if grid.key(child.pose) in closed:
                    continue
            heapq.heappush(heap, (child.f_s, next(counter), child.id))
    return SearchOutcome("failed", tree, None, expanded, time.perf_counter() - t0)


def _after(node: Node, control, pairwise: bool, world) -> int | None:
    """The control `control`'s expectation follows: the parent's (a pair), None for a child of
    a root at rest (the from-rest row), or itself (steady) without `pairwise` or after a
    re-plan's root (whose previous gait the tree does not hold)."""
    if not pairwise:
        return control.index
    if node.control is None:
        return None if world.at_rest else control.index
    return node.control
