"""The search tree every planner records: nodes in creation order, expansion order, edges."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from gaitplan.geometry import SE2
from gaitplan.plan.world import SimState


@dataclass
class Node:
    id: int
    parent: int | None
    control: int | None  # index into the control set of the edge parent -> this node
    g_s: float  # elapsed time at this node
    pose: SE2  # simulated pose if validated, else the expected one
    f_s: float = 0.0
    state: SimState | None = None  # None until the edge into it has been simulated
    path_xy_m: np.ndarray | None = None  # simulated reference-point path of the edge into it
    invalid_reason: str | None = None
    expansion_index: int | None = None  # order in which it was expanded, None if never
    reached_goal: bool = False
    duration_s: float | None = None  # how long the edge parent -> this node runs (None: root)

    @property
    def validated(self) -> bool:
        return self.state is not None


@dataclass
class SearchTree:
    nodes: list[Node] = field(default_factory=list)

    def add(self, **kwargs) -> Node:
        node = Node(id=len(self.nodes), **kwargs)
        self.nodes.append(node)
        return node

    def expanded(self) -> list[Node]:
        return sorted(
            (n for n in self.nodes if n.expansion_index is not None),
            key=lambda n: n.expansion_index,
        )

    def lineage(self, node: Node) -> list[Node]:
        """Nodes from the root to `node`."""
        chain = [node]
        while chain[-1].parent is not None:
            chain.append(self.nodes[chain[-1].parent])
        return chain[::-1]
