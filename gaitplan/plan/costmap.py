"""Obstacle-aware cost-to-go: shortest free-space distance to the goal disc over a 2-D grid.

The SBPL-style 2-D Dijkstra heuristic. Free space is the plane inside the bounds with every
cylinder inflated by the robot's footprint radius (the same rule the validity checker applies to
the reference point). A cell counts as free when any part of it may be free (its centre lies
within half a cell diagonal of free space), so the grid's free space contains the true one and
its shortest paths are never forced around a gap that is really open. Dijkstra runs once per
solve from every cell that touches the goal disc over the 16-connected grid (king and knight
moves; scipy's csgraph).

How admissible: a 16-connected grid path is at most `GRID_PATH_RATIO` (1.0275) times longer
than the straight segment it stands for (the worst direction lies halfway between two move
directions, 13.3° from each), and a query point and the goal disc each lie within half a
cell diagonal of their cells' centres. `CostToGo.lower_bound_m` therefore returns
``grid_distance / GRID_PATH_RATIO - sqrt(2) * resolution_m`` (never below the straight-line bound),
a lower bound of the true shortest free path up to the grid's resolution; a cell the grid finds
unreachable is unreachable for the robot too, and gives infinity.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from gaitplan.errors import PlannerError

__all__ = ["GRID_PATH_RATIO", "CostToGo", "cost_to_go"]

GRID_PATH_RATIO = 1 / math.cos(math.atan(0.5) / 2)  # worst 16-connected / Euclidean ratio
MOVES = ((0, 1), (1, 0), (1, 1), (1, -1), (1, 2), (2, 1), (2, -1), (1, -2))  # each edge once
MAX_CELLS = 4_000_000  # 2,000 × 2,000: about 1 s and 0.5 GB for Dijkstra here


@dataclass(frozen=True)
class CostToGo:
    """Grid of shortest free distances (m) to the goal disc; `inf` where the goal is unreachable.

    `distance_m` has shape ``(n_y, n_x)``; cell (i, j) has its centre at
    ``(x_min + (j + 0.5) * resolution_m, y_min + (i + 0.5) * resolution_m)``.
    """

    x_min: float
    y_min: float
    resolution_m: float
    distance_m: np.ndarray
    goal_xy: tuple[float, float]
    goal_radius_m: float

    def grid_distance_m(self, x: float, y: float) -> float:
        """The grid's shortest distance from the cell holding (x, y); `inf` outside the grid."""
        j = math.floor((x - self.x_min) / self.resolution_m)
        i = math.floor((y - self.y_min) / self.resolution_m)
        n_y, n_x = self.distance_m.shape
        if not (0 <= i < n_y and 0 <= j < n_x):
            return math.inf
        return float(self.distance_m[i, j])

    def lower_bound_m(self, x: float, y: float) -> float:
        """A lower bound (up to the grid resolution) of the free path length from (x, y) to the goal."""
        straight = max(
            0.0, math.hypot(x - self.goal_xy[0], y - self.goal_xy[1]) - self.goal_radius_m
        )
        grid = self.grid_distance_m(x, y)
        if math.isinf(grid):
            return math.inf
        return max(straight, grid / GRID_PATH_RATIO - math.sqrt(2) * self.resolution_m)


def cost_to_go(
    bounds: tuple[float, float, float, float],
    cylinders_xyr: Sequence[tuple[float, float, float]],
    goal_xy: tuple[float, float],
    goal_radius_m: float,
    footprint_radius_m: float,
    resolution_m: float = 0.05,
) -> CostToGo:
    """Dijkstra from the goal disc over the grid of (possibly) free cells.

    `bounds` is (x_min, x_max, y_min, y_max) in metres, `cylinders_xyr` the obstacles' centres and
    radii (m); a cylinder blocks the discs within `radius + footprint_radius_m` of its centre.
    """
    if not (math.isfinite(resolution_m) and resolution_m > 0):
        raise PlannerError(f"grid resolution must be a finite number > 0 m, got {resolution_m!r}")
    x_min, x_max, y_min, y_max = bounds
    n_x = max(1, math.ceil((x_max - x_min) / resolution_m))
    n_y = max(1, math.ceil((y_max - y_min) / resolution_m))
    if n_x * n_y > MAX_CELLS:
        raise PlannerError(
            f"a {resolution_m:g} m grid over the bounds has {n_x * n_y} cells, over the limit "
            f"of {MAX_CELLS}; use a coarser resolution"
        )
    xs = x_min + (np.arange(n_x) + 0.5) * resolution_m
    ys = y_min + (np.arange(n_y) + 0.5) * resolution_m
    gx, gy = np.meshgrid(xs, ys)  # (n_y, n_x)
    slack = resolution_m * math.sqrt(2) / 2
    free = (
        (gx >= x_min + footprint_radius_m - slack)
        & (gx <= x_max - footprint_radius_m + slack)
        & (gy >= y_min + footprint_radius_m - slack)
        & (gy <= y_max - footprint_radius_m + slack)
    )
    for cx, cy, radius in cylinders_xyr:
        free &= np.hypot(gx - cx, gy - cy) > radius + footprint_radius_m - slack
    goal_cells = np.hypot(gx - goal_xy[0], gy - goal_xy[1]) <= goal_radius_m + slack
    distance = np.full((n_y, n_x), np.inf)
    sources = np.flatnonzero((goal_cells & free).ravel())
    if sources.size:
        graph = _grid_graph(free, resolution_m)
        reached = dijkstra(graph, directed=False, indices=sources, min_only=True)
        distance = np.where(free, reached.reshape(n_y, n_x), np.inf)
    return CostToGo(x_min, y_min, resolution_m, distance, tuple(goal_xy), goal_radius_m)


def _grid_graph(free: np.ndarray, resolution_m: float) -> coo_matrix:
    """16-connected graph over the free cells, edge weights in metres."""
    n_y, n_x = free.shape
    index = np.arange(n_y * n_x).reshape(n_y, n_x)
    rows, cols, weights = [], [], []
    for di, dj in MOVES:
        i0, i1 = max(0, -di), n_y - max(0, di)
        j0, j1 = max(0, -dj), n_x - max(0, dj)
        a = (slice(i0, i1), slice(j0, j1))
        b = (slice(i0 + di, i1 + di), slice(j0 + dj, j1 + dj))
        both = free[a] & free[b]
        rows.append(index[a][both])
        cols.append(index[b][both])
        weights.append(np.full(int(both.sum()), resolution_m * math.hypot(di, dj)))
    return coo_matrix(
        (np.concatenate(weights), (np.concatenate(rows), np.concatenate(cols))),
        shape=(n_y * n_x, n_y * n_x),
    )
