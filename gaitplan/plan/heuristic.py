"""The informed A*'s distance-to-goal bound, by name: `grid` (obstacle-aware) or `euclidean`.

`euclidean` is the straight-line distance to the goal disc — blind to walls. `grid` is the
2-D cost-to-go of `gaitplan.plan.costmap` over the scenario's free space (cylinders inflated by
the robot's footprint), computed once per solve: never below the straight line, infinity where
the grid finds the goal unreachable. Both are in metres; the A* turns them into seconds by the
control set's top expected speed.

How admissible `grid` is: it is a lower bound of the shortest free path of the *reference
point* up to the grid resolution (see the costmap module: the 16-connected path ratio and half a
cell diagonal at each end are taken off). The footprint inflation is the validity checker's disc,
smaller than a long body such as snake7's, so the bound stays below the true path of the robot.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from gaitplan.errors import PlannerError
from gaitplan.plan.costmap import cost_to_go
from gaitplan.plan.problem import PlanningProblem

__all__ = [
    "DEFAULT_HEURISTIC",
    "DEFAULT_HEURISTIC_WEIGHTS",
    "HEURISTICS",
    "goal_distance_bound",
    "grid_resolution_m",
]

HEURISTICS = ("grid", "euclidean")
DEFAULT_HEURISTIC = "grid"
# A*'s default weight w in f = g + w·h, by heuristic. euclidean: the astar-weight study's 1.5.
# grid: 2.0, measured with the switch table's pair expectations on the hard suite and the 16
# shipped goals (tools/experiments/planning_hard/README.md, "Weight of the grid heuristic").
DEFAULT_HEURISTIC_WEIGHTS = {"grid": 2.0, "euclidean": 1.5}
GRID_RESOLUTION_M = 0.05  # the finest cell; coarser only when the bounds need more cells
GRID_MAX_CELLS = 400_000  # about 0.1 s of Dijkstra here

DistanceBound = Callable[[float, float], float]  # (x, y) m -> lower bound of the path (m)


def grid_resolution_m(bounds_area_m2: float) -> float:
    """`GRID_RESOLUTION_M`, coarsened so the bounds hold at most `GRID_MAX_CELLS` cells."""
    return max(GRID_RESOLUTION_M, math.sqrt(bounds_area_m2 / GRID_MAX_CELLS))


def goal_distance_bound(problem: PlanningProblem, heuristic: str) -> DistanceBound:
    """The named bound of the distance (m) from a point to the goal disc, built once per
    problem (`PlanningProblem.distance_bounds` keeps it for later searches)."""
    cached = problem.distance_bounds.get(heuristic)
    if cached is None:
        cached = problem.distance_bounds[heuristic] = _distance_bound(problem, heuristic)
    return cached


def _distance_bound(problem: PlanningProblem, heuristic: str) -> DistanceBound:
    goal = problem.scenario.goal
    if heuristic == "euclidean":
        return goal.distance_m
    if heuristic != "grid":
        raise PlannerError(
            f"--heuristic: unknown heuristic {heuristic!r}; expected one of {', '.join(HEURISTICS)}"
        )
    b = problem.scenario.bounds
    field = cost_to_go(
        (b.xmin, b.xmax, b.ymin, b.ymax),
        [(c.x, c.y, c.radius_m) for c in problem.scenario.obstacles],
        (goal.x, goal.y),
        goal.radius_m,
        problem.robot.footprint_radius_m,
        resolution_m=grid_resolution_m((b.xmax - b.xmin) * (b.ymax - b.ymin)),
    )
    return field.lower_bound_m
