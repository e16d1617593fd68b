"""The switch table's from-rest row in planning: `ControlSet.expected_delta` at the root picks
it when the library has one (schema 3); a re-plan's root and the steady-only search do not."""

from __future__ import annotations

import dataclasses
from pathlib import Path

from gaitplan.geometry import SE2
from gaitplan.library import load_library
from gaitplan.plan import load_problem
from gaitplan.plan.astar import _after
from gaitplan.plan.controls import controls_from_library
from gaitplan.plan.tree import SearchTree
from gaitplan.plan.world import PlanningWorld

ROOT = Path(__file__).resolve().parents[1]
LIBRARY = ROOT / "libraries" / "snake7_boknn.json"


def _with_row(library):
    """The shipped library with a from-rest row: each gait's pair entry after its neighbour (real
    simulated transitions, unlike the steady ones, so a wrong pick shows)."""
    t = library.switch.transitions
    n = len(library.gaits)
    row = tuple(t[(j + 1) % n][j] for j in range(n))
    return dataclasses.replace(
        library, switch=dataclasses.replace(library.switch, from_rest=row, n_rest_starts=8)
    )


def _delta(t) -> SE2:
    return SE2(t.dx_m, t.dy_m, t.dtheta_rad)


def test_expected_delta_at_the_root_uses_the_from_rest_row():
    v2 = load_library(LIBRARY)
    v3 = _with_row(v2)
    assert v3.schema_version == 3
    with_row, without = controls_from_library(v3), controls_from_library(v2)
    for c in with_row.controls:
        other = (c.index + 3) % len(with_row)
        assert with_row.expected_delta(c) == _delta(v3.switch.from_rest[c.index])
        assert with_row.expected_delta(c, None) != c.expected_delta
        assert with_row.expected_delta(c, c.index) == c.expected_delta  # steady after itself
        assert with_row.expected_delta(c, other) == _delta(v3.switch.transitions[other][c.index])
        assert without.expected_delta(c, None) == c.expected_delta  # schema 2: steady at the root


def test_only_a_root_at_rest_takes_the_row():
    problem = load_problem(ROOT / "scenarios" / "free" / "goal1.yaml", LIBRARY)
    world = PlanningWorld(problem)
    replan = world.starting_at(world.start_state)
    assert world.at_rest and not replan.at_rest
    tree = SearchTree()
    root = tree.add(parent=None, control=None, g_s=0.0, pose=world.start_pose)
    child = tree.add(parent=root.id, control=4, g_s=1.0, pose=world.start_pose)
    control = problem.controls.controls[2]
    assert _after(root, control, True, world) is None  # from rest: the row
    assert _after(root, control, True, replan) == 2  # a re-plan's root: steady
    assert _after(root, control, False, world) == 2  # steady-only search: steady everywhere
    assert _after(child, control, False, world) == 2
    assert _after(child, control, True, world) == 4  # the pair after the parent's gait
