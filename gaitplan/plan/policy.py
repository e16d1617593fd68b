"""A feedback policy over a gait library: value iteration on an (x, y, θ) lattice, once per scenario.

`LatticePolicy.build` computes V(x, y, θ), the expected time (s) to the goal disc when every
primitive moves as its gait's steady expectation says, over a lattice of the scenario's bounds
(`cell_m`, `n_headings`). A transition is refused when what the body sweeps (`gaitplan.plan.sweep`:
discs along every link, not the reference point's footprint disc) touches an obstacle or leaves
the bounds; one that carries the reference point into the goal disc ends there.

The lattice is optimistic (a disc is checked at the centre of the cell it rounds to, without
margin): V is a heuristic, like the A*'s cost-to-go. A decision (`decide`) is a two-primitive
lookahead from the observed pose: for every pair of gaits, the pair expectations after the gait
running now (the switch table's, when the library has one; from rest, the first primitive the
sweep simulated), each body sweep checked exactly against the cylinders with `margin_m`, then
V at the expected end pose; the cheapest first gait wins. No physics at decision time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from gaitplan.errors import PlannerError
from gaitplan.geometry import SE2, arc_points
from gaitplan.plan.adapt import NoCorrection, Predictor
from gaitplan.plan.sweep import Sweep, body_sweeps
from gaitplan.plan.tracking import (
    clearance_m,
    clearest_control,
    free_controls,
    sweep_is_free,
    transform,
)
from gaitplan.plan.world import PlanningWorld

DEFAULT_MARGIN_M = 0.03
DEFAULT_HEADINGS = 32
MIN_CELL_M = 0.05
MAX_CELLS = 40_000  # per heading layer: 200 x 200 at 0.05 m
MAX_SWEEPS = 500
ARC_POINTS = 16


@dataclass
class LatticePolicy:
    """V ``(n_headings, nx, ny)`` s over cells of `cell_m` from (`x0`, `y0`), heading bin k at
    angle ``-π + k·2π/n_headings``; the controls' sweeps and the scenario's geometry."""

    world: PlanningWorld
    sweeps: list[Sweep]
    value_s: np.ndarray
    cell_m: float
    x0: float
    y0: float
    margin_m: float
    iterations: int

    @classmethod
    def build(
        cls,
        world: PlanningWorld,
        *,
        margin_m: float = DEFAULT_MARGIN_M,
        n_headings: int = DEFAULT_HEADINGS,
    ) -> LatticePolicy:
        controls = world.problem.controls
        if not controls.has_expectations:
            raise PlannerError(
                f"executor policy needs expected transitions; control set {controls.name!r} "
                "has none (use a library)"
            )
        b = world.scenario.bounds
        area = (b.xmax - b.xmin) * (b.ymax - b.ymin)
        cell = max(MIN_CELL_M, math.sqrt(area / MAX_CELLS))
        nx, ny = int(math.ceil((b.xmax - b.xmin) / cell)), int(math.ceil((b.ymax - b.ymin) / cell))
        sweeps = body_sweeps(world)
        centres_x = b.xmin + (np.arange(nx) + 0.5) * cell
        centres_y = b.ymin + (np.arange(ny) + 0.5) * cell
        gx, gy = np.meshgrid(centres_x, centres_y, indexing="ij")
        clearance = clearance_m(world, gx, gy)  # (nx, ny), negative inside an obstacle
        goal = world.scenario.goal
        in_goal = np.hypot(gx - goal.x, gy - goal.y) <= goal.radius_m
        value = _value_iteration(controls, sweeps, clearance, in_goal, cell, n_headings)
        return cls(world, sweeps, value[0], cell, b.xmin, b.ymin, margin_m, value[1])

    @property
    def n_headings(self) -> int:
        return self.value_s.shape[0]

    def value_at(self, pose: SE2) -> float:
        """V (s) at `pose`, interpolated over the 8 lattice points around it (x, y, heading);
        corners that cannot reach the goal count as the worst reachable value plus ten
        primitives, and inf when all eight are such."""
        n_h, nx, ny = self.value_s.shape
        fh = (pose.theta + math.pi) / (2 * math.pi) * n_h
        fx = (pose.x - self.x0) / self.cell_m - 0.5
        fy = (pose.y - self.y0) / self.cell_m - 0.5
        h0, i0, j0 = int(math.floor(fh)), int(math.floor(fx)), int(math.floor(fy))
        th, tx, ty = fh - h0, fx - i0, fy - j0
        total, weight_sum, finite = 0.0, 0.0, []
        corners = []
        for dh, wh in ((0, 1 - th), (1, th)):
            for di, wx in ((0, 1 - tx), (1, tx)):
                for dj, wy in ((0, 1 - ty), (1, ty)):
                    i, j = i0 + di, j0 + dj
                    v = (
                        self.value_s[(h0 + dh) % n_h, i, j]
                        if 0 <= i < nx and 0 <= j < ny
                        else math.inf
                    )
                    corners.append((float(v), wh * wx * wy))
                    if math.isfinite(v):
                        finite.append(float(v))
        if not finite:
            return math.inf
        worst = max(finite) + 10 * self.world.problem.controls.duration_s
        for v, w in corners:
            total += w * (v if math.isfinite(v) else worst)
            weight_sum += w
        return total / weight_sum

    def decide(
        self, pose: SE2, previous: int | None, predictor: Predictor | None = None
    ) -> tuple[int | None, float]:
        """The gait to run from `pose` after control `previous` (None at the start), and its
        expected time to goal (s): a two-primitive lookahead with the pair expectations (the
        first primitive from rest when `previous` is None), every sweep checked exactly, then
        V; a gait whose continuations are all blocked is taken only when no other is left, and
        when every gait's sweep touches something (the obstacles are grown by the planner's
        clearance) the one whose sweep stays clearest, at cost inf: stopping there never
        arrives."""
        if predictor is None:
            predictor = self.predictor()
        best, best_key = None, (math.inf, math.inf)
        for first, end, reach_s in self._successors(pose, previous, predictor):
            cost = reach_s
            if cost is None:
                cost = math.inf
                for _, end2, reach2_s in self._successors(end, first, predictor):
                    later = self.value_at(end2) if reach2_s is None else reach2_s - self.dt_s
                    cost = min(cost, 2 * self.dt_s + later)
            # a free first move whose every continuation is blocked still beats standing still:
            # ranked after every finite one, by V at its end
            key = (cost, 0.0) if math.isfinite(cost) else (math.inf, self.value_at(end))
            if best is None or key < best_key:
                best, best_key = first, key
        if best is None:
            return clearest_control(self.world, pose, self.sweeps), math.inf
        return best, best_key[0]

    def predictor(self, model=None) -> Predictor:
        """The library's expectations (corrected by `model`, an adaptation model, if given)."""
        controls = self.world.problem.controls
        return Predictor(controls, [s.from_rest for s in self.sweeps], model or NoCorrection())

    @property
    def dt_s(self) -> float:
        return self.world.problem.controls.duration_s

    def _successors(self, pose: SE2, previous: int | None, predictor: Predictor):
        """(control, expected end pose, time to goal s if its arc enters the goal disc else None)
        for every control whose sweep from `pose` is free. An arc that enters the disc costs its
        time to the entry plus half a primitive times how far from the centre it passes (as a
        share of the radius): deep entries are preferred, since the arc is an expectation."""
        controls = self.world.problem.controls
        goal = self.world.scenario.goal
        free = free_controls(self.world, pose, self.sweeps, self.margin_m)
        for control, is_free in zip(controls.controls, free):
            if not is_free:
                continue
            delta = predictor.motion(control.index, previous)
            arc = arc_points(pose, delta, ARC_POINTS)
            gap = np.hypot(arc[:, 0] - goal.x, arc[:, 1] - goal.y)
            inside = np.flatnonzero(gap <= goal.radius_m)
            reach_s = None
            if inside.size:
                entry_s = inside[0] / (ARC_POINTS - 1) * self.dt_s
                reach_s = entry_s + 0.5 * self.dt_s * float(gap.min()) / goal.radius_m
            yield control.index, pose.compose(delta), reach_s

    def is_free(self, pose: SE2, sweep: Sweep) -> bool:
        """Whether `sweep` started at `pose` keeps `margin_m` from every obstacle and the bounds."""
        return sweep_is_free(self.world, pose, sweep, self.margin_m)


def _heading_bin(theta: float, n: int) -> int:
    return int(math.floor((theta + math.pi) / (2 * math.pi) * n + 0.5)) % n


def _value_iteration(controls, sweeps, clearance, in_goal, cell, n_headings):
    """V ``(n_headings, nx, ny)`` and the number of sweeps until it stopped changing."""
    nx, ny = clearance.shape
    headings = -math.pi + np.arange(n_headings) * 2 * math.pi / n_headings
    dt = controls.duration_s
    # per (heading, control): blocked start cells, goal-reaching start cells, next bin and shift
    blocked, reaching, moves = {}, {}, {}
    for h, theta in enumerate(headings):
        rot = SE2(0.0, 0.0, float(theta))
        for k, (control, sweep) in enumerate(zip(controls.controls, sweeps)):
            offsets = transform(rot, sweep.centres_m) / cell
            blocked[h, k] = _dilate(clearance, offsets, sweep.radii_m)
            path = transform(rot, sweep.reference_path_m) / cell
            reaching[h, k] = _dilate_mask(in_goal, path) & ~blocked[h, k]
            end = rot.compose(control.expected_delta)
            moves[h, k] = (
                _heading_bin(end.theta, n_headings),
                int(round(end.x / cell)),
                int(round(end.y / cell)),
            )
    pad = max(max(abs(m[1]), abs(m[2])) for m in moves.values()) + 1
    value = np.full((n_headings, nx, ny), np.inf)
    value[:, in_goal] = 0.0
    for iteration in range(1, MAX_SWEEPS + 1):
        padded = np.full((n_headings, nx + 2 * pad, ny + 2 * pad), np.inf)
        padded[:, pad : pad + nx, pad : pad + ny] = value
        new = value.copy()
        for (h, k), (h2, di, dj) in moves.items():
            cost = dt + padded[h2, pad + di : pad + di + nx, pad + dj : pad + dj + ny]
            cost = np.where(reaching[h, k], dt, cost)
            cost[blocked[h, k]] = np.inf
            np.minimum(new[h], cost, out=new[h])
        new[:, in_goal] = 0.0
        if np.array_equal(new, value):
            return value, iteration
        value = new
    return value, MAX_SWEEPS


def _dilate(clearance: np.ndarray, offsets: np.ndarray, radii: np.ndarray) -> np.ndarray:
    """Start cells from which some disc (offset in cells, rounded; radius m) has less than its
    radius of clearance at the cell centre it lands in: optimistic by up to half a cell
    diagonal, which the exact check of every decision (`LatticePolicy.is_free`) does not pay."""
    nx, ny = clearance.shape
    out = np.zeros((nx, ny), dtype=bool)
    cells = np.round(offsets).astype(int)
    order = np.lexsort((cells[:, 1], cells[:, 0]))
    cells, need = cells[order], radii[order]
    unique, start = np.unique(cells, axis=0, return_index=True)
    worst = np.maximum.reduceat(need, start)
    pad = int(np.abs(unique).max()) + 1
    padded = np.full((nx + 2 * pad, ny + 2 * pad), -np.inf)
    padded[pad : pad + nx, pad : pad + ny] = clearance
    for (di, dj), r in zip(unique, worst):
        out |= padded[pad + di : pad + di + nx, pad + dj : pad + dj + ny] < r
    return out


def _dilate_mask(mask: np.ndarray, offsets: np.ndarray) -> np.ndarray:
    """Start cells from which some offset (cells) lands in `mask`."""
    nx, ny = mask.shape
    cells = np.unique(np.round(offsets).astype(int), axis=0)
    pad = int(np.abs(cells).max()) + 1
    padded = np.zeros((nx + 2 * pad, ny + 2 * pad), dtype=bool)
    padded[pad : pad + nx, pad : pad + ny] = mask
    out = np.zeros((nx, ny), dtype=bool)
    for di, dj in cells:
        out |= padded[pad + di : pad + di + nx, pad + dj : pad + dj + ny]
    return out
