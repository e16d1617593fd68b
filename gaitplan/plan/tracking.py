"""Tracking a planned path with gait primitives: the gait that brings the robot back onto it.

`PathTracker.choose` picks, from the observed pose, the gait whose two-primitive motion ends
closest to the plan's next two waypoints — position error in metres plus `HEADING_WEIGHT_M` per
radian of heading error, and for the plan's last waypoint the distance to the goal disc — where
"next" is counted from the waypoint nearest the robot, so a robot that runs slow (more
friction) or fast is not asked to catch up with a clock. A path into the goal disc ends the
lookahead at its depth (deeper is better). Both primitives' motions are the library's pair
expectations, a move whose body sweep touches an obstacle costing `BLOCKED_SWEEP_M` more; the
first primitive of the best candidates is then simulated in the nominal model from the
observed pose, so the body's actual shape and transient are what decides a collision.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from gaitplan.geometry import SE2, arcs_points, wrap_angle
from gaitplan.plan.adapt import Predictor, corrected
from gaitplan.plan.propagation import Edge
from gaitplan.plan.scenario import Cylinder
from gaitplan.plan.sweep import Sweep
from gaitplan.plan.world import PlanningWorld

HEADING_WEIGHT_M = 0.3  # metres of position error one radian of heading error counts as
# what an expected move whose steady-state sweep touches an obstacle adds to its cost (m): the
# sweeps are conservative (every disc over a whole primitive), so in a dense scene they block
# the plan's own gait, which the physics check then finds free
BLOCKED_SWEEP_M = 0.5
SIMULATED_FIRST = 6  # gaits simulated first (the best by the expected lookahead)
MARGIN_M = 0.0  # beyond the clearance the planner already grew the obstacles by
ARC_POINTS = 16


def clearance_m(
    world: PlanningWorld, x: np.ndarray, y: np.ndarray, obstacles: Sequence[Cylinder] | None = None
) -> np.ndarray:
    """Distance (m) from each point to the nearest obstacle surface or bounds edge (< 0 inside
    an obstacle or outside the bounds); among `obstacles` only, when given (a subset of the
    world's)."""
    b = world.scenario.bounds
    out = np.minimum(np.minimum(x - b.xmin, b.xmax - x), np.minimum(y - b.ymin, b.ymax - y))
    obstacles = world.scenario.obstacles if obstacles is None else obstacles
    if obstacles:  # every point against every cylinder at once
        cx, cy, r = np.array([(c.x, c.y, c.radius_m) for c in obstacles]).T
        x, y = np.asarray(x)[..., None], np.asarray(y)[..., None]
        out = np.minimum(out, (np.hypot(x - cx, y - cy) - r).min(axis=-1))
    return out


def transform(pose: SE2, xy: np.ndarray) -> np.ndarray:
    """Points ``(n, 2)`` given in `pose`'s frame, in the world frame."""
    c, s = math.cos(pose.theta), math.sin(pose.theta)
    return xy @ np.array([[c, s], [-s, c]]) + [pose.x, pose.y]


def sweep_is_free(world: PlanningWorld, pose: SE2, sweep: Sweep, margin_m: float) -> bool:
    """Whether `sweep` started at `pose` keeps `margin_m` from every obstacle and the bounds."""
    xy = transform(pose, sweep.centres_m)
    return bool((clearance_m(world, xy[:, 0], xy[:, 1]) >= sweep.radii_m + margin_m).all())


def clearest_control(world: PlanningWorld, pose: SE2, sweeps: list[Sweep]) -> int:
    """The control whose sweep started at `pose` stays farthest from the obstacles and bounds
    (its worst disc's clearance, m): what to run when none is free."""

    def worst_clearance(sweep: Sweep) -> float:
        xy = transform(pose, sweep.centres_m)
        return float((clearance_m(world, xy[:, 0], xy[:, 1]) - sweep.radii_m).min())

    return max(range(len(sweeps)), key=lambda k: worst_clearance(sweeps[k]))


def free_controls(
    world: PlanningWorld, pose: SE2, sweeps: list[Sweep], margin_m: float
) -> np.ndarray:
    """``(n_controls,)`` whether each sweep started at `pose` keeps `margin_m` free: every
    sweep's discs checked in one vectorised pass."""
    centres = np.concatenate([s.centres_m for s in sweeps])
    radii = np.concatenate([s.radii_m for s in sweeps])
    xy = transform(pose, centres)
    # a cylinder farther from `pose` than every disc reaches cannot block one: left out
    reach_m = float(np.hypot(centres[:, 0], centres[:, 1]).max() + radii.max()) + margin_m
    near = [
        c
        for c in world.scenario.obstacles
        if math.hypot(c.x - pose.x, c.y - pose.y) - c.radius_m < reach_m
    ]
    ok = clearance_m(world, xy[:, 0], xy[:, 1], near) >= radii + margin_m
    starts = np.cumsum([0] + [len(s.radii_m) for s in sweeps[:-1]])
    return np.logical_and.reduceat(ok, starts)


@dataclass(frozen=True)
class Move:
    """One primitive from a pose: the control, its end pose, and how deep its path goes into
    the goal disc (closest approach to the centre minus the radius, m: ≤ 0; None: misses it)."""

    control: int
    end: SE2
    goal_depth_m: float | None
    sweep_blocked: bool = False  # its expected steady-state sweep touches an obstacle


@dataclass
class PathTracker:
    """The plan's waypoints ``(k, 3)`` (x m, y m, θ rad; the start first) in `world`, and the
    controls' sweeps. `index` is the waypoint the robot was last nearest to."""

    world: PlanningWorld
    sweeps: list[Sweep]
    waypoints: np.ndarray
    index: int = 0
    stuck: bool = False  # the last choice found no free gait (the clearest one was taken)

    def choose(
        self,
        pose: SE2,
        previous: int | None,
        predictor: Predictor,
        simulate: Callable[[list[int], int], list[Edge]],
        margins: int = 1,
        out_of_time: Callable[[], bool] | None = None,
        min_free_s: float | None = None,
    ) -> int:
        """The gait to run next from `pose` after control `previous` (None at the start).

        `simulate` gives the edges of the given controls from `pose`, simulated in the nominal
        model among the obstacles grown by margin level 0, 1, … `margins` − 1, from the widest
        down. The first primitive is checked in physics: at the widest margin the
        `SIMULATED_FIRST` best gaits by the expected lookahead, then the others if none of
        those is free, then the same at each narrower margin; a gait whose edge collides,
        tips or leaves the bounds is no candidate, and the others are ranked with the
        simulated end pose (plus the adaptation model's correction). Once `out_of_time()`
        says the decision's budget is spent, no further group, nor the rest of one in
        batches of `SIMULATED_FIRST`, is simulated. When none is
        free, the simulated gait that stays free longest, if that is at least `min_free_s`
        (the executor checks it again by then, and cuts it short if it would collide), before
        the clearest sweep."""
        self.stuck = False
        ahead = self.waypoints[self.index :, :2]
        self.index += int(np.argmin(np.hypot(ahead[:, 0] - pose.x, ahead[:, 1] - pose.y)))
        costs = {
            m.control: self._lookahead_cost(m, previous, predictor)
            for m in self._expected_moves(pose, previous, predictor)
        }
        ranked = sorted(range(len(self.sweeps)), key=lambda k: costs.get(k, math.inf))
        best = ranked[:SIMULATED_FIRST]
        rest = ranked[SIMULATED_FIRST:]
        tries = [(group, level) for level in range(margins) for group in (best, rest)]
        partly: dict[int, float] = {}  # control -> how long its narrowest-margin edge stays free
        first, spent = True, False
        for group, level in tries:
            moves, edges_of = [], {}
            # simulated `SIMULATED_FIRST` at a time, so that a library with many gaits (the
            # archive's added) stops within its budget too; all of them, it is one batch
            for chunk in (
                group[i : i + SIMULATED_FIRST] for i in range(0, len(group), SIMULATED_FIRST)
            ):
                if not first and out_of_time is not None and out_of_time():
                    spent = True
                    break
                first = False
                edges = simulate(chunk, level)
                edges_of.update(zip(chunk, edges))
                moves += [
                    self._simulated_move(pose, c, e, predictor)
                    for c, e in zip(chunk, edges)
                    if e.valid
                ]
            if moves:
                return min(
                    moves, key=lambda m: self._lookahead_cost(m, previous, predictor)
                ).control
            for c, edge in edges_of.items():
                partly[c] = edge.free_s or 0.0
            if spent:
                break
        longest = max(partly, key=lambda c: (partly[c], -costs.get(c, math.inf)), default=None)
        if min_free_s is not None and longest is not None and partly[longest] >= min_free_s:
            self.stuck = True
            return longest
        return self._clearest(pose)

    def _targets(self) -> list[int]:
        last = len(self.waypoints) - 1
        return [min(self.index + k, last) for k in (1, 2)]

    def _lookahead_cost(self, first: Move, previous: int | None, predictor: Predictor) -> float:
        """`first`'s error to the next waypoint plus the best expected second primitive's error
        to the one after (a move into the goal disc: its depth, ≤ 0, and nothing more)."""
        if first.goal_depth_m is not None:
            return first.goal_depth_m + _blocked_cost(first)
        target1, target2 = self._targets()
        seconds = self._expected_moves(first.end, first.control, predictor)
        second = min(
            (
                _blocked_cost(m)
                + (m.goal_depth_m if m.goal_depth_m is not None else self._error(m.end, target2))
                for m in seconds
            ),
            default=math.inf,
        )
        return self._error(first.end, target1) + second + _blocked_cost(first)

    def _error(self, pose: SE2, target: int) -> float:
        """Position error (m) to waypoint `target` plus `HEADING_WEIGHT_M` per radian of
        heading error; to the last one, the distance to the goal disc (the plan's end pose is
        only where the plan happened to enter it)."""
        if target == len(self.waypoints) - 1:
            return self.world.scenario.goal.distance_m(pose.x, pose.y)
        x, y, theta = self.waypoints[target]
        position = math.hypot(pose.x - x, pose.y - y)
        return position + HEADING_WEIGHT_M * abs(wrap_angle(pose.theta - theta))

    def _clearest(self, pose: SE2) -> int:
        self.stuck = True
        return clearest_control(self.world, pose, self.sweeps)

    def _goal_depths_m(self, paths_xy: np.ndarray) -> list[float | None]:
        """How deep each path ``(m, n, 2)`` goes into the goal disc (closest approach to the
        centre minus the radius, m: ≤ 0; None: it misses)."""
        goal = self.world.scenario.goal
        closest = np.hypot(paths_xy[..., 0] - goal.x, paths_xy[..., 1] - goal.y).min(axis=1)
        return [d if d <= 0 else None for d in (float(c) - goal.radius_m for c in closest)]

    def _simulated_move(self, pose: SE2, control: int, edge: Edge, predictor: Predictor) -> Move:
        delta = corrected(pose.relative(edge.end_pose), predictor.model.correction(control))
        return Move(control, pose.compose(delta), self._goal_depths_m(edge.path_xy_m[None])[0])

    def _expected_moves(self, pose: SE2, previous: int | None, predictor: Predictor):
        """The expected `Move` of every control, marked where its sweep from `pose` touches
        an obstacle (every control's arc and sweep checked in one vectorised step)."""
        free = free_controls(self.world, pose, self.sweeps, MARGIN_M)
        n = len(self.world.problem.controls.controls)
        deltas = [predictor.motion(k, previous) for k in range(n)]
        arcs = arcs_points(pose, np.array([d.as_array() for d in deltas]), ARC_POINTS)
        for k, (delta, depth) in enumerate(zip(deltas, self._goal_depths_m(arcs))):
            yield Move(k, pose.compose(delta), depth, not free[k])


def _blocked_cost(move: Move) -> float:
    return BLOCKED_SWEEP_M if move.sweep_blocked else 0.0
