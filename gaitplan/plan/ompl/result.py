"""An OMPL run's tree as a `SearchTree`, and the run's `SearchOutcome`."""

from __future__ import annotations

import time

from gaitplan.plan.propagation_log import PropagationLog
from gaitplan.plan.search import SearchOutcome
from gaitplan.plan.tree import Node, SearchTree


def search_outcome(
    status: str, log: PropagationLog, tree_keys, goal_key: int | None, t0: float
) -> SearchOutcome:
    """`nodes_expanded` counts the tree's vertices; `t0` is the run's perf_counter start."""
    tree, node_of = tree_from_log(log, tree_keys)
    goal_node = node_of.get(goal_key) if goal_key is not None else None
    n_vertices = sum(1 for n in tree.nodes if n.expansion_index is not None)
    return SearchOutcome(status, tree, goal_node, n_vertices, time.perf_counter() - t0)


def tree_from_log(log: PropagationLog, tree_keys) -> tuple[SearchTree, dict[int, Node]]:
    """Vertices in creation (key) order, each with its `expansion_index`, then the rejected
    propagations out of those vertices (no index)."""
    goal = log.problem.scenario.goal
    speed = log.problem.controls.top_speed_m_s
    tree = SearchTree()
    node_of: dict[int, Node] = {}
    for key in sorted(set(int(k) for k in tree_keys) | {0}):
        rec = log.records[key]
        if rec.parent is not None and rec.parent not in node_of:
            continue  # cannot happen with one-primitive edges: a vertex's parent is a vertex
        node = tree.add(
            parent=None if rec.parent is None else node_of[rec.parent].id,
            control=rec.gait,
            g_s=rec.g_s,
            duration_s=None if rec.parent is None else log.problem.controls.duration_s,
            pose=rec.pose,
            f_s=rec.g_s + goal.distance_m(rec.pose.x, rec.pose.y) / speed,
            state=rec.state,
            path_xy_m=rec.path_xy_m,
            expansion_index=len(node_of),
            reached_goal=rec.reached_goal,
        )
        node_of[key] = node
    for rec in log.records:
        if not rec.valid and rec.parent in node_of:
            tree.add(
                parent=node_of[rec.parent].id,
                control=rec.gait,
                g_s=rec.g_s,
                duration_s=log.problem.controls.duration_s,
                pose=rec.pose,
                path_xy_m=rec.path_xy_m,
                invalid_reason=rec.reason,
            )
    return tree, node_of
