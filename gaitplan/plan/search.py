"""What every planner reports: a status, the tree it grew, the node the plan ends at."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from gaitplan.plan.tree import Node, SearchTree

# Called as the search goes: (nodes expanded or propagations so far, best distance to goal in m).
Progress = Callable[[int, float], None]

STATUSES = ("solved", "failed", "timeout")


@dataclass
class SearchOutcome:
    status: str  # one of STATUSES
    tree: SearchTree
    goal_node: Node | None
    nodes_expanded: int
    wall_time_s: float
