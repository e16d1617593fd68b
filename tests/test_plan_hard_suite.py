"""The hard planning suite: every scenario loads and its goal is reachable for the footprint."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from gaitplan.plan import load_problem
from gaitplan.plan.heuristic import goal_distance_bound

HARD = sorted(Path("scenarios/hard").glob("*.yaml"))
KINDS = {"trap", "zigzag", "corridor_uturn", "narrow_gap", "dense_field", "maze"}


def test_the_suite_holds_every_kind():
    assert {p.stem for p in HARD} >= KINDS


@pytest.mark.parametrize("path", HARD, ids=lambda p: p.stem)
def test_start_and_goal_are_connected_in_the_costmap(path):
    problem = load_problem(path)  # refuses a start or goal that is not free
    sc = problem.scenario
    bound = goal_distance_bound(problem, "grid")
    free_m = bound(sc.start.x, sc.start.y)
    assert math.isfinite(free_m)
    if path.stem != "dense_field":  # the field threads between cylinders, no detour needed
        # the straight line is blocked: the free way is at least 5 % longer
        assert free_m > 1.05 * sc.goal.distance_m(sc.start.x, sc.start.y)
