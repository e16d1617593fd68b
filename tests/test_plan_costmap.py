"""The grid cost-to-go is a lower bound of the true free path length, and sees walls."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gaitplan.errors import PlannerError
from gaitplan.plan.costmap import cost_to_go

R_INFLATED = 1.1  # a 1 m cylinder inflated by a 0.1 m footprint
GOAL = (3.0, 0.0)


def _around_circle_m(p: tuple[float, float], q: tuple[float, float], radius: float) -> float:
    """Exact shortest path from p to q around a disc of `radius` at the origin (both outside it)."""
    p, q = np.asarray(p), np.asarray(q)
    d = q - p
    t = np.clip(-(p @ d) / (d @ d), 0.0, 1.0)
    if np.linalg.norm(p + t * d) >= radius:
        return float(np.linalg.norm(d))  # the segment misses the disc
    a, b = np.linalg.norm(p), np.linalg.norm(q)
    angle = math.acos(np.clip(p @ q / (a * b), -1.0, 1.0))
    arc = angle - math.acos(radius / a) - math.acos(radius / b)
    return math.sqrt(a * a - radius * radius) + math.sqrt(b * b - radius * radius) + radius * arc


@pytest.fixture(scope="module")
def field():
    return cost_to_go((-5, 5, -5, 5), [(0.0, 0.0, 1.0)], GOAL, 0.05, 0.1, resolution_m=0.05)


def test_never_above_the_exact_shortest_path_around_a_cylinder(field):
    checked = 0
    for x in np.linspace(-4.8, 4.8, 41):
        for y in np.linspace(-4.8, 4.8, 41):
            if math.hypot(x, y) < R_INFLATED + 0.01:
                continue
            exact_m = _around_circle_m((x, y), GOAL, R_INFLATED) - 0.05
            assert field.lower_bound_m(x, y) <= exact_m + 1e-9, (x, y)
            checked += 1
    assert checked > 1500


def test_sees_the_wall_the_straight_line_ignores(field):
    exact_m = _around_circle_m((-3.0, 0.0), GOAL, R_INFLATED) - 0.05  # 6.37 m, straight 5.95 m
    bound_m = field.lower_bound_m(-3.0, 0.0)
    assert bound_m > 5.95 + 0.15  # the detour is 0.42 m; the bound keeps half of it
    assert bound_m >= 0.95 * exact_m


def test_a_closed_ring_makes_the_goal_unreachable():
    ring = [(1.5 * math.cos(a), 1.5 * math.sin(a), 0.3) for a in np.linspace(0, 2 * math.pi, 24)]
    field = cost_to_go((-4, 4, -4, 4), ring, (0.0, 0.0), 0.3, 0.1, resolution_m=0.05)
    assert math.isinf(field.lower_bound_m(3.0, 3.0))
    assert field.lower_bound_m(0.5, 0.0) <= 0.2 + 1e-9


@pytest.mark.parametrize("resolution", [0.0, -1.0, math.nan, 1e-5])
def test_bad_resolutions_are_refused(resolution):
    with pytest.raises(PlannerError):
        cost_to_go((-5, 5, -5, 5), [], GOAL, 0.3, 0.1, resolution_m=resolution)
