"""Tracking a planned path with gait primitives: the gait that brings the robot back onto it.

`PathTracker.choose` picks, from the observed pose, the gait whose two-primitive expected motion
(pair expectations, as the informed A* uses them; every body sweep checked against the obstacles
with a margin) ends closest to the plan's next two waypoints — position error in metres plus
`HEADING_WEIGHT_M` per radian of heading error; the second primitive is tried after the
`SECOND_LEVEL` best first ones only — where "next" is counted from the waypoint
nearest the robot, so a robot that runs slow (more friction) or fast is not asked to catch up
with a clock. An arc that enters the goal disc ends the lookahead at no further cost.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from gaitplan.geometry import SE2, arc_points, wrap_angle
from gaitplan.plan.adapt import Predictor
from gaitplan.plan.sweep import Sweep
from gaitplan.plan.world import PlanningWorld

HEADING_WEIGHT_M = 0.3  # metres of position error one radian of heading error counts as
SECOND_LEVEL = 5  # the first moves closest to the next waypoint that get a second primitive
MARGIN_M = 0.0  # beyond the clearance the planner already grew the obstacles by
ARC_POINTS = 16


def clearance_m(world: PlanningWorld, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Distance (m) from each point to the nearest obstacle surface or bounds edge (< 0 inside
    an obstacle or outside the bounds)."""
    b = world.scenario.bounds
    out = np.minimum(np.minimum(x - b.xmin, b.xmax - x), np.minimum(y - b.ymin, b.ymax - y))
    for c in world.scenario.obstacles:
        out = np.minimum(out, np.hypot(x - c.x, y - c.y) - c.radius_m)
    return out


def transform(pose: SE2, xy: np.ndarray) -> np.ndarray:
    """Points ``(n, 2)`` given in `pose`'s frame, in the world frame."""
    c, s = math.cos(pose.theta), math.sin(pose.theta)
    return xy @ np.array([[c, s], [-s, c]]) + [pose.x, pose.y]


def sweep_is_free(world: PlanningWorld, pose: SE2, sweep: Sweep, margin_m: float) -> bool:
    """Whether `sweep` started at `pose` keeps `margin_m` from every obstacle and the bounds."""
    xy = transform(pose, sweep.centres_m)
    return bool((clearance_m(world, xy[:, 0], xy[:, 1]) >= sweep.radii_m + margin_m).all())


def free_controls(
    world: PlanningWorld, pose: SE2, sweeps: list[Sweep], margin_m: float
) -> np.ndarray:
    """``(n_controls,)`` whether each sweep started at `pose` keeps `margin_m` free: every
    sweep's discs checked in one vectorised pass."""
    centres = np.concatenate([s.centres_m for s in sweeps])
    radii = np.concatenate([s.radii_m for s in sweeps])
    xy = transform(pose, centres)
    ok = clearance_m(world, xy[:, 0], xy[:, 1]) >= radii + margin_m
    starts = np.cumsum([0] + [len(s.radii_m) for s in sweeps[:-1]])
    return np.logical_and.reduceat(ok, starts)


@dataclass
class PathTracker:
    """The plan's waypoints ``(k, 3)`` (x m, y m, θ rad; the start first) in `world`, and the
    controls' sweeps. `index` is the waypoint the robot was last nearest to."""

    world: PlanningWorld
    sweeps: list[Sweep]
    waypoints: np.ndarray
    index: int = 0

    def choose(self, pose: SE2, previous: int | None, predictor: Predictor) -> int:
        """The gait to run next from `pose` after control `previous` (None at the start); when
        every gait's sweep touches an obstacle, the one whose sweep stays clearest."""
        ahead = self.waypoints[self.index :, :2]
        self.index += int(np.argmin(np.hypot(ahead[:, 0] - pose.x, ahead[:, 1] - pose.y)))
        last = len(self.waypoints) - 1
        targets = [self.waypoints[min(self.index + k, last)] for k in (1, 2)]
        firsts = [
            (0.0 if reached else self._error(end, targets[0]), first, end, reached)
            for first, end, reached in self._successors(pose, previous, predictor)
        ]
        firsts.sort(key=lambda f: f[0])
        best, best_cost = (firsts[0][1], math.inf) if firsts else (None, math.inf)
        for cost, first, end, reached in firsts[:SECOND_LEVEL]:
            if not reached:
                cost += min(
                    (
                        0.0 if reached2 else self._error(end2, targets[1])
                        for _, end2, reached2 in self._successors(end, first, predictor)
                    ),
                    default=math.inf,
                )
            if cost < best_cost:
                best, best_cost = first, cost
        if best is None:  # every sweep touches something: the gait that stays clearest
            best = max(range(len(self.sweeps)), key=lambda k: self._worst_clearance(pose, k))
        return best

    def _worst_clearance(self, pose: SE2, k: int) -> float:
        sweep = self.sweeps[k]
        xy = transform(pose, sweep.centres_m)
        return float((clearance_m(self.world, xy[:, 0], xy[:, 1]) - sweep.radii_m).min())

    @staticmethod
    def _error(pose: SE2, target: np.ndarray) -> float:
        position = math.hypot(pose.x - target[0], pose.y - target[1])
        return position + HEADING_WEIGHT_M * abs(wrap_angle(pose.theta - target[2]))

    def _successors(self, pose: SE2, previous: int | None, predictor: Predictor):
        """(control, expected end pose, whether its arc enters the goal disc) for every control
        whose sweep from `pose` is free."""
        controls = self.world.problem.controls
        goal = self.world.scenario.goal
        free = free_controls(self.world, pose, self.sweeps, MARGIN_M)
        for control, is_free in zip(controls.controls, free):
            if not is_free:
                continue
            delta = predictor.motion(control.index, previous)
            arc = arc_points(pose, delta, ARC_POINTS)
            reached = bool(
                (np.hypot(arc[:, 0] - goal.x, arc[:, 1] - goal.y) <= goal.radius_m).any()
            )
            yield control.index, pose.compose(delta), reached
