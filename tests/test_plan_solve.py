"""Planning end to end on real scenarios: A* plans, MuJoCo executes, Rerun records."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest
from click.testing import CliRunner

from gaitplan import api
from gaitplan.cli import main
from gaitplan.geometry import SE2
from gaitplan.plan import (
    PhysicsPropagator,
    PlanningProblem,
    PlanningWorld,
    SolveRequest,
    library_controls,
    load_scenario,
    scenario_from_dict,
    solve,
)
from gaitplan.viz.readback import read_recording
from gaitplan.worlds import Terrain, World


def _solve(scenario, controls, planner=None, **options):
    """`gaitplan.plan.solve` of (scenario, controls) with one request."""
    problem = PlanningProblem.of(scenario, controls)
    return solve(problem, SolveRequest.of(problem, planner=planner, **options))


@pytest.fixture(scope="module")
def solved_goal(tmp_path_factory):
    """`gaitplan solve` on an obstacle goal through the CLI, with its JSON and recording."""
    out = tmp_path_factory.mktemp("solve")
    result = CliRunner().invoke(
        main,
        [
            "solve",
            "scenarios/goal7.yaml",
            "--rrd",
            str(out / "g.rrd"),
            "--out",
            str(out / "g.json"),
        ],
    )
    return result, json.loads((out / "g.json").read_text()), out / "g.rrd"


@pytest.mark.slow
def test_cli_solve_reaches_goal_without_collision(solved_goal):
    result, data, _ = solved_goal
    assert result.exit_code == 0, result.output
    assert data["status"] == "solved" and data["planner"] == "astar"
    assert data["executed"]["reached_goal"] and not data["executed"]["collided"]
    assert data["executed"]["final_distance_m"] < 0.3
    for key in (
        "nodes_expanded",
        "physics_propagations",
        "sim_time_s",
        "wall_time_s",
        "plan",
        "waypoints",
    ):
        assert key in data
    assert data["physics_propagations"] >= len(data["plan"]) > 0
    assert all(set(step) == {"gait", "duration_s"} for step in data["plan"])
    assert len(data["waypoints"]) == len(data["plan"]) + 1
    end = data["executed"]["trajectory"][-1]
    assert np.hypot(end[0] - 0.0, end[1] + 3.0) < 0.6  # near goal7 (0, -3)
    centre_m = np.hypot(end[0] - 0.0, end[1] + 3.0)
    if data["executed"]["final_distance_m"] == 0.0:  # the summary says where it ended
        assert f"ended inside the goal disc, {centre_m:.2f} m from its centre" in result.output
    else:
        assert (
            f"{data['executed']['final_distance_m']:.2f} m outside the goal disc" in result.output
        )
    assert " s planning" in result.output.splitlines()[0]


def test_recording_holds_every_entity_and_one_node_per_expansion(solved_goal):
    _, data, rrd = solved_goal
    entities = read_recording(rrd)
    for name in ("obstacles", "goal", "start", "tree/nodes", "tree/edges", "path", "executed"):
        assert f"/world/{name}" in entities, name
    nodes = entities["/world/tree/nodes"]
    assert "expansion" in nodes.timelines
    assert nodes.rows == data["nodes_expanded"]
    assert sorted(nodes.index["expansion"]) == list(range(data["nodes_expanded"]))
    links = [e for e in entities if e.startswith("/world/robot/link") and e.count("/") == 3]
    assert len(links) == 7 and all("sim_time" in entities[e].timelines for e in links)


@pytest.mark.slow
def test_free_goal_solves_and_same_seed_gives_same_plan():
    scenario = load_scenario("scenarios/free/goal3.yaml")
    controls = library_controls(scenario, None)
    a = _solve(scenario, controls).result
    b = _solve(scenario, controls).result
    assert a.reached_goal and not a.executed.collided
    assert a.plan == b.plan and a.waypoints == b.waypoints and a.nodes_expanded == b.nodes_expanded


@pytest.mark.slow
def test_plain_astar_simulates_every_child(tmp_path):
    scenario = load_scenario("scenarios/free/goal1.yaml")
    controls = library_controls(scenario, None)
    sol = _solve(scenario, controls, planner="astar-plain")
    r = sol.result
    assert r.reached_goal
    assert all(n.validated or n.invalid_reason for n in sol.tree.nodes)  # nothing left unsimulated
    assert r.physics_propagations == len(sol.tree.nodes) - 1


def boxed_in(tmp_path):
    """A goal walled in by touching cylinders: unreachable."""
    ring = [
        {
            "type": "cylinder",
            "x": 2.5 + 0.6 * np.cos(a),
            "y": 0.6 * np.sin(a),
            "radius": 0.2,
            "height": 0.5,
        }
        for a in np.linspace(0, 2 * np.pi, 13)[:-1]
    ]
    data = {
        "name": "boxed",
        "robot": "snake7",
        "library": str(__import__("pathlib").Path("libraries/snake7_boknn.json").resolve()),
        "start": {"x": 0.0, "y": 0.0, "theta": 0.0},
        "goal": {"x": 2.5, "y": 0.0, "radius": 0.2},
        "bounds": {"xmin": -1.0, "xmax": 4.0, "ymin": -1.5, "ymax": 1.5},
        "obstacles": [{k: float(v) if k != "type" else v for k, v in c.items()} for c in ring],
    }
    import yaml

    path = tmp_path / "boxed.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


@pytest.mark.slow
def test_unreachable_goal_exits_2_and_still_records(tmp_path):
    rrd = tmp_path / "boxed.rrd"
    out = tmp_path / "boxed.json"
    result = CliRunner().invoke(
        main,
        [
            "solve",
            str(boxed_in(tmp_path)),
            "--time-limit",
            "8",
            "--rrd",
            str(rrd),
            "--out",
            str(out),
        ],
    )
    assert result.exit_code == 2, result.output
    data = json.loads(out.read_text())
    assert data["status"] in ("failed", "timeout") and data["plan"] == []
    assert not data["executed"]["reached_goal"]
    assert "/world/tree/nodes" in read_recording(rrd)


def test_edges_continue_exactly_and_obstacles_are_physical(snake7):
    """A child edge starts where its parent ended; a cylinder in the way invalidates the edge."""
    base = {
        "name": "wall",
        "robot": "snake7",
        "start": {"x": 0.0, "y": 0.0, "theta": 0.0},
        "goal": {"x": 3.0, "y": 0.0, "radius": 0.3},
        "bounds": {"xmin": -5.0, "xmax": 5.0, "ymin": -5.0, "ymax": 5.0},
    }
    free = PlanningWorld(_problem(snake7, base))
    physics = PhysicsPropagator(free)
    params = snake7.default_params
    first = physics.simulate(free.start_state, params, 1.0)
    second = physics.simulate(first.end_state, params, 1.0)
    assert first.valid and second.valid
    assert np.allclose(second.path_xy_m[0], first.path_xy_m[-1])
    assert second.end_pose.x > first.end_pose.x > 0.1  # it keeps slithering forward
    blocked = dict(
        base, obstacles=[{"type": "cylinder", "x": 0.75, "y": 0.0, "radius": 0.15, "height": 0.5}]
    )
    world = PlanningWorld(_problem(snake7, blocked))
    edge = PhysicsPropagator(world).simulate(world.start_state, params, 1.5)
    assert not edge.valid and edge.reason == "collision"
    assert world.start_pose.distance_to(0.0, 0.0) < 0.02 and isinstance(world.start_pose, SE2)


@pytest.mark.slow
def test_every_control_drive_gives_bit_identical_edges():
    """The A*'s propagator runs the CPG of all 15 gaits at once from a parent state; each
    child's edge is bit-for-bit the edge simulated on its own, after a switch and after a
    steady run alike."""
    scenario = load_scenario("scenarios/hard/trap.yaml")
    problem = PlanningProblem.of(scenario, library_controls(scenario, None))
    world = PlanningWorld(problem)
    alone, batched = PhysicsPropagator(world), PhysicsPropagator(world, drive_every_control=True)
    controls = problem.controls.controls
    parent = alone.propagate(world.start_pose, world.start_state, controls[3]).end_state
    for control in controls:
        a = alone.propagate(world.start_pose, parent, control)
        b = batched.propagate(world.start_pose, parent, control)
        assert np.array_equal(a.end_state.physics, b.end_state.physics)
        assert np.array_equal(a.end_state.cpg, b.end_state.cpg)
        assert a.reason == b.reason and np.array_equal(a.path_xy_m, b.path_xy_m)
    assert batched.n_propagations == alone.n_propagations - 1 == len(controls)


def test_start_pose_is_placed_where_the_scenario_says(snake7):
    base = {
        "name": "placed",
        "robot": "snake7",
        "start": {"x": 1.0, "y": -2.0, "theta": 2.0},
        "goal": {"x": 3.0, "y": 0.0, "radius": 0.3},
        "bounds": {"xmin": -5.0, "xmax": 5.0, "ymin": -5.0, "ymax": 5.0},
    }
    world = PlanningWorld(_problem(snake7, base))
    assert np.allclose(world.start_pose.as_array(), [1.0, -2.0, 2.0], atol=1e-6)
    edge = PhysicsPropagator(world).simulate(world.start_state, snake7.default_params, 2.0)
    moved = world.start_pose.relative(edge.end_pose)
    assert moved.x > 0.4 and abs(moved.y) < 0.2  # forward in its own (rotated) frame


def _problem(spec, scenario: dict) -> PlanningProblem:
    """A scenario without a library, planned with the shipped library's gaits."""
    sc = scenario_from_dict(scenario)
    return PlanningProblem(sc, spec, library_controls(sc, "libraries/snake7_boknn.json"))


def _goal8(pairwise: bool):
    scenario = load_scenario("scenarios/goal8.yaml")
    controls = library_controls(scenario, None)
    assert controls.has_switches  # the shipped library is schema version 2
    return scenario, controls if pairwise else dataclasses.replace(controls, switch=None)


@pytest.mark.slow
def test_goal8_gives_the_reference_plan_and_counts():
    """Informed A* with the euclidean heuristic on goal8 and steady expectations only (a library
    without a switch table): the plan, 8 expansions and 45 physics propagations of the
    reference implementation (a refactoring that changes them changed the planner's
    behaviour)."""
    r = _solve(*_goal8(pairwise=False), heuristic="euclidean").result
    assert r.plan == ((0, 1.0), (6, 1.0), (12, 1.0), (13, 1.0))
    assert (r.nodes_expanded, r.physics_propagations) == (8, 45)
    assert r.reached_goal


@pytest.mark.slow
def test_goal8_with_the_default_grid_heuristic_gives_its_pinned_plan_and_counts():
    """The grid heuristic (its default weight 2.0), steady expectations: 10 expansions and 53
    propagations, one gait more than the euclidean plan (tools/experiments/planning_hard/)."""
    r = _solve(*_goal8(pairwise=False)).result
    assert r.plan == ((0, 1.0), (5, 1.0), (12, 1.0), (14, 1.0), (13, 1.0))
    assert (r.nodes_expanded, r.physics_propagations) == (10, 53)
    assert r.reached_goal


@pytest.mark.slow
def test_goal8_with_the_switch_table_gives_its_pinned_plans_and_counts():
    """The default: the grid heuristic with the shipped library's switch table (pair
    expectations after a gait switch), weight 2.0: 9 expansions, 41 propagations, a 4-gait plan; the
    euclidean heuristic with the table: 15 expansions, 65 propagations, 4 gaits
    (tools/experiments/switch_expectations/)."""
    scenario, controls = _goal8(pairwise=True)
    grid = _solve(scenario, controls).result
    assert grid.plan == ((0, 1.0), (6, 1.0), (12, 1.0), (14, 1.0))
    assert (grid.nodes_expanded, grid.physics_propagations) == (9, 41)
    euclidean = _solve(scenario, controls, heuristic="euclidean").result
    assert euclidean.plan == ((5, 1.0), (3, 1.0), (7, 1.0), (14, 1.0))
    assert (euclidean.nodes_expanded, euclidean.physics_propagations) == (15, 65)
    assert grid.reached_goal and euclidean.reached_goal


def test_execution_reproduces_a_physics_checked_plan_on_rough_ground():
    """On ±1 cm bumps the executed run ends exactly where the planner's rollouts did: every edge
    starts from the physics state alone, as in the planner (MuJoCo's solver warm start carried
    across edges moved this plan 0.26 m, tools/experiments/world_transfer/warmstart.py)."""
    rough = World(name="rough", terrain=Terrain(amplitude_m=0.01, wavelength_m=0.4, size_m=20.0))
    scenario = dataclasses.replace(load_scenario("scenarios/goal2.yaml"), world=rough)
    r = api.solve(scenario, allow_world_mismatch=True).result
    assert r.status == "solved" and len(r.plan) > 2
    planned_end = np.array(r.waypoints[-1])
    executed_end = r.executed.trajectory[-1]
    assert np.allclose(executed_end[:2], planned_end[:2], atol=1e-9)
    assert abs(np.angle(np.exp(1j * (executed_end[2] - planned_end[2])))) < 1e-9
    assert r.executed.reached_goal and not r.executed.collided
