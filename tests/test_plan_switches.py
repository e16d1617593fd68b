"""The informed A* with a switch table: a child whose gait differs from its parent's gets the
pair expectation, the others the steady one; `--require-switches` refuses a table-less set."""

from __future__ import annotations

import dataclasses

import pytest

from gaitplan.errors import InputError
from gaitplan.evaluate.outcome import Transition
from gaitplan.geometry import SE2
from gaitplan.plan import (
    PhysicsPropagator,
    PlanningProblem,
    PlanningWorld,
    library_controls,
    load_scenario,
)
from gaitplan.plan.astar import run_astar
from gaitplan.plan.controls import require_switches


def _skewed(t: Transition) -> Transition:
    """A pair expectation no steady one resembles: half the advance, a 0.7 rad left turn."""
    return dataclasses.replace(t, dx_m=0.5 * t.dx_m, dtheta_rad=t.dtheta_rad + 0.7)


@pytest.fixture(scope="module")
def goal8_with_a_skewed_table():
    scenario = load_scenario("scenarios/goal8.yaml")
    controls = library_controls(scenario, None)
    n = len(controls)
    table = tuple(
        tuple(None if i == j else _skewed(controls.controls[j].transition) for j in range(n))
        for i in range(n)
    )
    return scenario, dataclasses.replace(controls, switch=table)


def _delta(t: Transition) -> SE2:
    return SE2(t.dx_m, t.dy_m, t.dtheta_rad)


@pytest.mark.slow
@pytest.mark.parametrize("pairwise", [True, False])
def test_astar_children_get_the_pair_expectation_after_a_switch(
    goal8_with_a_skewed_table, pairwise
):
    scenario, controls = goal8_with_a_skewed_table
    world = PlanningWorld(PlanningProblem.of(scenario, controls))
    outcome = run_astar(
        PhysicsPropagator(world), time_limit_s=60.0, max_expansions=3, pairwise=pairwise
    )
    nodes = outcome.tree.nodes
    checked = {"switch": 0, "same": 0, "root": 0}
    for node in nodes[1:]:
        if node.validated or node.invalid_reason is not None:
            continue  # its pose is the simulated one
        parent = nodes[node.parent]
        control = controls.controls[node.control]
        steady = parent.pose.compose(_delta(control.transition))
        pair = (
            parent.pose.compose(_delta(controls.switch[parent.control][node.control]))
            if parent.control is not None and parent.control != node.control
            else None
        )
        kind = "root" if parent.control is None else ("same" if pair is None else "switch")
        expected = pair if (kind == "switch" and pairwise) else steady
        assert node.pose.as_array() == pytest.approx(expected.as_array(), abs=1e-12)
        checked[kind] += 1
    assert checked["switch"] > 0 and checked["same"] > 0 and checked["root"] > 0


def test_require_switches_refuses_a_set_without_a_table(goal8_with_a_skewed_table):
    _, controls = goal8_with_a_skewed_table
    require_switches(controls)  # has one
    steady = dataclasses.replace(controls, switch=None)
    with pytest.raises(InputError, match="has no gait-switch table .a schema_version 1 library"):
        require_switches(steady)
    assert (
        controls.expected_delta(controls.controls[3], None) == controls.controls[3].expected_delta
    )
    assert steady.expected_delta(controls.controls[3], 2) == controls.controls[3].expected_delta
