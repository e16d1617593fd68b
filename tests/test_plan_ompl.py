"""OMPL control planners over the gait library: rounding, reproducibility, recording, SST."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from gaitplan.plan import (
    PhysicsPropagator,
    PlannerOptions,
    PlanningProblem,
    PlanningWorld,
    SolveRequest,
    get_planner,
    library_controls,
    load_scenario,
    solve,
)
from gaitplan.plan.ompl.space import gait_index
from gaitplan.viz import write_recording
from gaitplan.viz.readback import read_recording


def _solve(scenario, controls, planner=None, **options):
    """`gaitplan.plan.solve` of (scenario, controls) with one request."""
    problem = PlanningProblem.of(scenario, controls)
    return solve(problem, SolveRequest.of(problem, planner=planner, **options))


def test_control_rounds_to_the_nearest_gait_and_stays_in_range():
    n = 15
    assert [gait_index(u, n) for u in (-0.5, -0.2, 0.49, 0.5, 6.6, 13.5, 14.49, 14.5)] == [
        0,
        0,
        0,
        1,
        7,
        14,
        14,
        14,
    ]
    # the control space [-0.5, n-0.5] splits into n equal cells, one per gait
    u = np.linspace(-0.5, n - 0.5, 15001)[:-1]
    counts = np.bincount([gait_index(v, n) for v in u], minlength=n)
    assert counts.min() == counts.max() == 1000


@pytest.fixture(scope="module")
def free_goal():
    scenario = load_scenario("scenarios/free/goal1.yaml")
    return scenario, library_controls(scenario, None)


@pytest.fixture(scope="module")
def physics_rrt(free_goal):
    scenario, controls = free_goal
    return _solve(scenario, controls, "rrt", time_limit_s=120, max_propagations=1500)


@pytest.mark.slow
def test_physics_rrt_plan_reaches_the_goal_in_mujoco(physics_rrt):
    sol = physics_rrt
    r = sol.result
    assert r.status == "solved" and r.reached_goal and not r.executed.collided
    vertices = [n for n in sol.tree.nodes if n.expansion_index is not None]
    assert r.nodes_expanded == len(vertices)
    # every propagation was simulated from its parent's full state; tree vertices are the valid ones
    assert r.physics_propagations >= r.nodes_expanded - 1
    assert all(n.validated and n.invalid_reason is None for n in vertices)
    chain = sol.tree.lineage(sol.goal_node)
    for parent, child in zip(chain, chain[1:]):
        assert np.allclose(child.path_xy_m[0], [parent.pose.x, parent.pose.y], atol=1e-6)
    assert [g for g, _ in r.plan] == [n.control for n in chain[1:]]


def test_tree_appears_in_the_recording_in_creation_order(physics_rrt, tmp_path):
    rrd = write_recording(physics_rrt, tmp_path / "rrt.rrd")
    entities = read_recording(rrd)
    n = physics_rrt.result.nodes_expanded
    nodes = entities["/world/tree/nodes"]
    assert "expansion" in nodes.timelines and nodes.rows == n
    assert sorted(nodes.index["expansion"]) == list(range(n))
    assert entities["/world/tree/edges"].rows == n - 1  # one simulated edge per non-root vertex
    for name in ("path", "executed", "goal", "start"):
        assert f"/world/{name}" in entities, name


@pytest.mark.slow
def test_expected_propagation_runs_without_physics(free_goal):
    scenario, controls = free_goal
    sol = _solve(
        scenario, controls, "rrt", time_limit_s=60, propagation="expected", max_propagations=3000
    )
    r = sol.result
    assert r.status == "solved" and r.plan
    assert r.physics_propagations == 0  # the search never touched MuJoCo ...
    assert r.executed is not None  # ... but the plan was still executed there
    assert all(n.state is None for n in sol.tree.nodes[1:])
    # the composed expected poses are what the planner believed: the goal edge crosses the disc
    path = sol.goal_node.path_xy_m
    assert min(scenario.goal.distance_m(x, y) for x, y in path) < 0.05


@pytest.mark.parametrize("planner", ["kpiece", "est"])
def test_kpiece_and_est_solve_a_free_goal(free_goal, planner):
    scenario, controls = free_goal
    r = _solve(
        scenario, controls, planner, time_limit_s=60, propagation="expected", max_propagations=3000
    ).result
    assert r.status == "solved" and len(r.waypoints) == len(r.plan) + 1


@pytest.mark.slow
def test_sst_path_no_longer_than_rrt_at_equal_budget():
    scenario = load_scenario("scenarios/goal7.yaml")  # around the ring of cylinders
    controls = library_controls(scenario, None)
    budget = 3000
    rrt = _solve(scenario, controls, "rrt", propagation="expected", max_propagations=budget).result
    sst = _solve(scenario, controls, "sst", propagation="expected", max_propagations=budget).result
    assert rrt.status == sst.status == "solved"
    duration = lambda r: sum(d for _, d in r.plan)  # noqa: E731
    assert duration(sst) <= duration(rrt)
    # witness pruning keeps the tree sparse: far fewer vertices than propagations
    assert sst.nodes_expanded < budget / 2


@pytest.mark.slow
def test_sst_same_seed_and_budget_same_plan(free_goal, snake7):
    scenario, controls = free_goal
    options = PlannerOptions(seed=4, propagation="expected", max_propagations=800)
    plans = []
    for _ in range(2):
        world = PlanningWorld(PlanningProblem(scenario, snake7, controls), seed=4)
        out = get_planner("sst").plan(PhysicsPropagator(world), options)
        plans.append([n.control for n in out.tree.lineage(out.goal_node)[1:]])
    assert plans[0] == plans[1] and plans[0]


def _cli_solve(tmp_path, name: str) -> tuple[dict, str]:
    out = tmp_path / f"{name}.json"
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "gaitplan.cli",
            "solve",
            "scenarios/free/goal3.yaml",
            "--planner",
            "rrt",
            "--max-propagations",
            "400",
            "--seed",
            "3",
            "--rrd",
            str(tmp_path / f"{name}.rrd"),
            "--out",
            str(out),
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode in (0, 2), proc.stderr
    return json.loads(out.read_text()), proc.stderr


@pytest.mark.slow
def test_cli_same_seed_and_budget_same_plan_and_a_quiet_terminal(tmp_path):
    """Two `gaitplan solve` processes, same seed and propagation budget: same plan; no leaks."""
    a, err_a = _cli_solve(tmp_path, "a")
    b, err_b = _cli_solve(tmp_path, "b")
    assert a["planner"] == "rrt" and a["plan"]
    for key in ("plan", "waypoints", "nodes_expanded", "physics_propagations"):
        assert a[key] == b[key], key
    for err in (err_a, err_b):
        assert "leaked" not in err and "nanobind" not in err
        assert "Info:" not in err and "Warning:" not in err and "Error:" not in err


@pytest.mark.slow  # over a second: kept out of the fast loop
def test_goal_bias_is_declared_by_rrt_and_sst_alone_and_pulls_their_trees_to_the_goal(free_goal):
    """`goal_bias` lives only in the RRT/SST declarations (`gaitplan.plan.planners`); from
    there the CLI lists it, `api.solve` takes it, checks its range and refuses it for A*. With
    every sample in the goal disc (1.0) the tree's nodes end nearer the goal on average than
    with none (0.0), over the same four seeds and budget (expected propagation; measured:
    about 1.5 m against 3.3 m)."""
    from click.testing import CliRunner

    from gaitplan import api
    from gaitplan.cli import main
    from gaitplan.errors import InputError, PlannerError

    help_text = " ".join(CliRunner().invoke(main, ["solve", "--help"]).output.split())
    assert "--goal-bias FLOAT RRT, SST: share of the samples drawn in the goal disc" in help_text
    with pytest.raises(InputError, match=r"goal_bias must be a finite number in \[0, 1\], got 2"):
        api.solve("scenarios/free/goal1.yaml", planner="rrt", goal_bias=2.0)
    with pytest.raises(PlannerError, match="goal_bias: planner astar does not read it"):
        api.solve("scenarios/free/goal1.yaml", planner="astar", goal_bias=0.5)
    scenario, controls = free_goal
    goal = scenario.goal
    for planner in ("rrt", "sst"):
        mean_m = {0.0: [], 1.0: []}
        for seed in range(4):
            for bias in mean_m:
                tree = _solve(
                    scenario, controls, planner, seed=seed, propagation="expected",
                    max_propagations=300, goal_bias=bias,
                ).tree  # fmt: skip
                distances_m = [goal.distance_m(n.pose.x, n.pose.y) for n in tree.nodes]
                mean_m[bias].append(np.mean(distances_m))
        assert np.mean(mean_m[1.0]) < np.mean(mean_m[0.0]), (planner, mean_m)
