"""The A*'s heuristics: the grid one sees walls the straight line ignores, and pays for it."""

from __future__ import annotations

import math

import pytest

from gaitplan.errors import PlannerError
from gaitplan.plan import SolveRequest, load_problem, solve
from gaitplan.plan.heuristic import goal_distance_bound, grid_resolution_m

TRAP = "scenarios/hard/trap.yaml"


def test_grid_bound_is_above_the_straight_line_behind_the_trap_wall():
    problem = load_problem(TRAP)
    grid = goal_distance_bound(problem, "grid")
    straight = goal_distance_bound(problem, "euclidean")
    assert straight(0.0, 0.0) == pytest.approx(3.7)  # the goal disc is 4 m ahead, radius 0.3
    # the way out of the U is behind the start: around a 1.6 m arm and back, over 8 m
    assert grid(0.0, 0.0) > 8.0
    assert grid(4.0, 0.0) == 0.0


def test_unknown_heuristic_is_refused_in_one_line():
    with pytest.raises(PlannerError, match="--heuristic: unknown heuristic 'manhattan'"):
        goal_distance_bound(load_problem(TRAP), "manhattan")


def test_grid_resolution_is_coarsened_only_for_large_bounds():
    assert grid_resolution_m(100.0) == 0.05
    assert grid_resolution_m(1e6) == pytest.approx(math.sqrt(1e6 / 400_000))


@pytest.mark.slow
def test_on_the_trap_the_grid_heuristic_expands_fewer_nodes_than_the_euclidean_one():
    """Real physics: the grid A* solves the trap; given the same number of expansions, the
    euclidean one (today's) has not found a plan yet."""
    problem = load_problem(TRAP)
    grid = solve(problem, SolveRequest.of(problem, planner="astar", heuristic="grid")).result
    assert grid.status == "solved" and grid.reached_goal
    request = SolveRequest.of(
        problem, planner="astar", heuristic="euclidean", max_expansions=grid.nodes_expanded
    )
    euclidean = solve(problem, request).result
    assert euclidean.status == "timeout"


def test_the_help_texts_quote_the_default_weights():
    """The CLI's help and `api.solve`'s docstring state the weights without importing the
    planner (the CLI stays light); this keeps them equal to the ones the A* uses."""
    from click.testing import CliRunner

    from gaitplan import api
    from gaitplan.cli import main
    from gaitplan.plan.heuristic import DEFAULT_HEURISTIC_WEIGHTS as w

    help_text = " ".join(CliRunner().invoke(main, ["solve", "--help"]).output.split())
    assert f"[default: grid {w['grid']:.1f}, euclidean {w['euclidean']:.1f}]" in help_text
    doc = " ".join(api.solve.__doc__.split())
    assert (
        f"weight {w['grid']:.1f}) or ``euclidean`` (straight line, weight {w['euclidean']:.1f})"
        in doc
    )
