"""The planning problem's parts: one validity checker, the planner registry, problem loading."""

from __future__ import annotations

from pathlib import Path

import pytest

from gaitplan.errors import InputError, PlannerError
from gaitplan.plan import (
    PLANNERS,
    Drive,
    PhysicsPropagator,
    PlannerOptions,
    PlanningWorld,
    get_planner,
    load_problem,
)

ROOT = Path(__file__).resolve().parents[1]
GOAL1 = ROOT / "scenarios" / "goal1.yaml"  # ring of 0.25 m cylinders at 1.5 m; bounds ±5 m


def test_validity_is_the_footprint_disc_inside_the_bounds_and_clear_of_cylinders():
    problem = load_problem(GOAL1)
    v, r = problem.validity, problem.robot.footprint_radius_m
    assert r == pytest.approx(0.1)
    assert v.is_free(0.0, 0.0)
    # a cylinder at (1.5, 0) with radius 0.25: the disc touches it closer than 0.35 m to its axis
    assert v.inside_bounds(1.5 - 0.34, 0.0) and not v.clear_of_obstacles(1.5 - 0.34, 0.0)
    assert v.clear_of_obstacles(1.5 - 0.36, 0.0) and v.is_free(1.5 - 0.36, 0.0)
    # the bounds hold the whole disc
    assert v.inside_bounds(5.0 - 0.1, 0.0) and not v.inside_bounds(5.0 - 0.09, 0.0)
    assert not v.is_free(-5.0 + 0.05, 3.0)


def test_registry_names_every_planner_and_what_it_needs():
    assert list(PLANNERS) == [
        "astar",
        "astar-euclidean",
        "astar-euclidean-steady",
        "astar-plain",
        "rrt",
        "kpiece",
        "est",
        "sst",
    ]
    assert [n for n, p in PLANNERS.items() if p.needs_expectations] == [
        "astar",
        "astar-euclidean",
        "astar-euclidean-steady",
    ]
    assert get_planner("astar").progress_unit == "nodes expanded"
    assert get_planner("sst").progress_unit == "propagations"
    with pytest.raises(PlannerError, match="unknown planner 'dijkstra'; expected one of astar, "):
        get_planner("dijkstra")


def test_a_random_set_loads_with_its_drive_and_informed_planning_refuses_it():
    problem = load_problem(GOAL1, control_set="random-torque", control_count=4, control_seed=2)
    assert problem.controls.drive is Drive.TORQUE and len(problem.controls) == 4
    assert problem.controls.name == "random-torque-s2"
    assert load_problem(GOAL1).controls.drive is Drive.CPG
    physics = PhysicsPropagator(PlanningWorld(problem))
    with pytest.raises(PlannerError, match="needs expected transitions.*use astar-plain"):
        get_planner("astar").plan(physics, PlannerOptions())
    with pytest.raises(PlannerError, match="use --propagation physics"):
        get_planner("rrt").plan(physics, PlannerOptions(propagation="expected"))
    with pytest.raises(InputError, match="unknown control set 'random-walk'"):
        load_problem(GOAL1, control_set="random-walk")


def test_a_torque_edge_bends_the_joints_its_servos_would_hold_at_rest():
    """Constant torques, servos turned into motors: the yaw joints leave their rest angles,
    pushed in the torques' directions; the CPG state is untouched."""
    problem = load_problem(GOAL1, control_set="random-torque", control_count=1, control_seed=0)
    world = PlanningWorld(problem)
    control = problem.controls.controls[0]
    edge = PhysicsPropagator(world).propagate(world.start_pose, world.start_state, control)
    model = world.model
    adr = [1 + model.joint(f"j{i}").qposadr[0] for i in range(1, 7)]  # state: time, qpos, ...
    bend = edge.end_state.physics[adr] - world.start_state.physics[adr]
    strong = abs(control.params) > 0.2  # N·m
    assert strong.any() and (abs(bend[strong]) > 0.05).all()
    assert (bend[strong] * control.params[strong] > 0).all()
    assert (edge.end_state.cpg == world.start_state.cpg).all()
