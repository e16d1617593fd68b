"""Closed-loop execution: disturbance files and draws, the executed robot, executors, robustness."""

from __future__ import annotations

import dataclasses
import math
import subprocess
import sys
from pathlib import Path

import mujoco
import numpy as np
import pytest

import gaitplan
from gaitplan.bench.robustness import wilson_interval
from gaitplan.geometry import SE2
from gaitplan.plan import PlanningWorld, load_problem
from gaitplan.plan.adapt import Predictor
from gaitplan.plan.closed_loop import PlannedRun
from gaitplan.plan.disturbance import (
    DISTURBANCE_PRESETS,
    Disturbance,
    DisturbanceDraw,
    draw_disturbance,
    load_disturbance,
)
from gaitplan.plan.execute import RobotRun
from gaitplan.plan.executors import get_executor
from gaitplan.plan.policy import LatticePolicy
from gaitplan.plan.propagation import ExpectedPropagator, PhysicsPropagator
from gaitplan.plan.replan import way_on_steps
from gaitplan.plan.scenario import Cylinder
from gaitplan.plan.summary import solve_text
from gaitplan.plan.sweep import AXIS_SPACING_M, body_sweeps
from gaitplan.plan.tracking import (
    PathTracker,
    clearance_m,
    clearest_control,
    free_controls,
    transform,
)
from gaitplan.plan.tree import Node
from gaitplan.plan.world import SimState

ROOT = Path(__file__).resolve().parents[1]
GOAL1 = ROOT / "scenarios" / "goal1.yaml"
GOAL8 = ROOT / "scenarios" / "goal8.yaml"


def _cli(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "gaitplan.cli", *args], capture_output=True, text=True, cwd=cwd
    )


# ---------------------------------------------------------------- disturbance files


def test_presets_load_and_moderate_holds_at_least_the_acceptance_level():
    presets = {name: load_disturbance(name) for name in DISTURBANCE_PRESETS}
    assert presets["none"].is_nominal and not presets["mild"].is_nominal
    m = presets["moderate"]
    assert m.start_sigma_m == (0.03, 0.03) and m.start_sigma_theta_rad == pytest.approx(
        math.radians(2), abs=1e-3
    )
    assert m.friction_scale == (0.8, 1.25) and m.actuator_scale == (0.9, 1.1)
    assert m.mass_scale == (0.9, 1.1) and m.control_noise == 0.02
    assert m.pose_sigma_m == 0.01 and m.pose_sigma_theta_rad == pytest.approx(
        math.radians(1), abs=1e-3
    )
    levels = [presets[n] for n in ("mild", "moderate", "severe")]
    assert [d.control_noise for d in levels] == sorted(d.control_noise for d in levels)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("frictionscale: [0.9, 1.1]\n", "frictionscale is not a known key"),
        ("friction_scale: [1.2, 0.8]\n", "lo <= hi"),
        ("friction_scale: [0.9]\n", "friction_scale must have 2 items"),
        ("control_noise: -0.1\n", "control_noise must be >= 0"),
        ("start: {sigma_x_m: .nan}\n", "start.sigma_x_m must be a finite number"),
        ("pushes: {force_per_kg_N: 2.0, duration_s: 0.2}\n", "pushes.rate_hz is missing"),
        ("world: venus\n", "world: world 'venus' is neither a preset"),
        ("- 1\n", "must be a mapping"),
    ],
)
def test_a_bad_disturbance_file_is_one_line_naming_file_and_key(tmp_path, text, message):
    path = tmp_path / "d.yaml"
    path.write_text(text)
    with pytest.raises(gaitplan.InputError) as exc:
        load_disturbance(path)
    assert message in str(exc.value) and str(path) in str(exc.value)
    assert "\n" not in str(exc.value)


@pytest.mark.slow
def test_bad_execution_flags_exit_1_with_one_line_and_write_nothing(tmp_path):
    out = tmp_path / "r.json"
    for args, message in (
        (["--disturb", "sever"], "--disturb: 'sever' is neither a preset"),
        (["--disturb", str(tmp_path / "missing.yaml")], "--disturb"),
        (["--draws", "0"], "--draws"),
        (["--execute", "closed"], "--execute 'closed' is unknown"),
        (["--clearance", "-1"], "--clearance"),
    ):
        proc = _cli("solve", str(GOAL8), "--out", str(out), "--rrd", str(tmp_path / "x.rrd"), *args)
        assert proc.returncode == 1, (args, proc.stderr)
        assert proc.stderr.count("\n") == 1 and message in proc.stderr, proc.stderr
    assert list(tmp_path.iterdir()) == []


def test_draw_k_is_a_function_of_seed_and_k_only():
    d = load_disturbance("severe")
    a, b = draw_disturbance(d, 7, 3, 6, 20), draw_disturbance(d, 7, 3, 6, 20)
    other = draw_disturbance(d, 7, 4, 6, 20)
    assert a.start_error == b.start_error and a.friction_scale == b.friction_scale
    np.testing.assert_array_equal(a.actuator_scales, b.actuator_scales)
    assert a.start_error != other.start_error
    assert (
        0.6 <= a.friction_scale <= 1.5
        and ((a.actuator_scales >= 0.8) & (a.actuator_scales <= 1.2)).all()
    )
    assert a.mass_scales[0] == 1.0  # the world body is never scaled


# ---------------------------------------------------------------- the executed robot


@pytest.fixture(scope="module")
def goal1():
    solution = gaitplan.solve(GOAL1)
    return solution


def _unit_draw(world: PlanningWorld, **changes) -> DisturbanceDraw:
    fields = {
        "start_error": (0.0, 0.0, 0.0),
        "friction_scale": 1.0,
        "actuator_scales": np.ones(len(world.spec.actuators)),
        "mass_scales": np.ones(world.model.nbody),
    }
    fields.update(changes)
    return DisturbanceDraw(
        Disturbance(name="unit"),
        0,
        fields["start_error"],
        fields["friction_scale"],
        fields["actuator_scales"],
        fields["mass_scales"],
        np.random.default_rng(0),
    )


def _run_plan(world, draw, plan) -> RobotRun:
    run = RobotRun(world, draw)
    for gait, duration_s in plan:
        if run.finished:
            break
        run.run(world.problem.controls.controls[gait].params, duration_s)
    return run


@pytest.mark.slow
def test_a_draw_of_unit_factors_is_the_model_itself(goal1):
    world, plan = goal1.world, goal1.result.plan
    nominal = _run_plan(world, None, plan).execution()
    unit = _run_plan(world, _unit_draw(world), plan).execution()
    np.testing.assert_array_equal(nominal.trajectory, unit.trajectory)
    assert unit.reached_goal and nominal.time_to_goal_s == unit.time_to_goal_s


@pytest.mark.slow
def test_less_friction_and_weaker_actuators_change_where_the_plan_goes(goal1):
    world, plan = goal1.world, goal1.result.plan
    nominal = _run_plan(world, None, plan).execution().trajectory[-1]
    for change in (
        {"friction_scale": 0.6},
        {"actuator_scales": np.full(len(world.spec.actuators), 0.8)},
    ):
        end = _run_plan(world, _unit_draw(world, **change), plan).execution().trajectory[-1]
        assert math.hypot(*(end[:2] - nominal[:2])) > 0.05, change


@pytest.mark.slow
def test_the_run_starts_at_the_start_plus_the_drawn_error(goal1):
    world = goal1.world
    run = RobotRun(world, _unit_draw(world, start_error=(0.05, -0.04, 0.1)))
    pose = run.true_pose()
    assert pose.x == pytest.approx(0.05, abs=1e-6) and pose.y == pytest.approx(-0.04, abs=1e-6)
    assert pose.theta == pytest.approx(0.1, abs=1e-6)


@pytest.mark.slow
def test_the_observed_pose_carries_the_estimate_noise_and_the_truth_does_not(goal1):
    world = goal1.world
    d = Disturbance(name="noisy", pose_sigma_m=0.05, pose_sigma_theta_rad=0.05)
    run = RobotRun(world, draw_disturbance(d, 0, 0, len(world.spec.actuators), world.model.nbody))
    true = run.true_pose()
    seen = np.array([run.observe().as_array() for _ in range(400)])
    assert np.std(seen[:, 0] - true.x) == pytest.approx(0.05, rel=0.2)
    assert run.true_pose() == true


# ---------------------------------------------------------------- executors


@pytest.mark.slow
def test_open_loop_undisturbed_is_the_plan_as_before(goal1):
    ex = goal1.result.executed
    assert ex.executor == "open-loop" and ex.reached_goal and not ex.collided
    assert [d.control for d in ex.decisions][: len(goal1.result.plan)] == [
        g for g, _ in goal1.result.plan
    ]


@pytest.mark.slow
def test_the_policy_values_the_goal_at_zero_and_picks_a_free_gait():
    problem = load_problem(GOAL8)
    world = PlanningWorld(problem)
    policy = LatticePolicy.build(world)
    goal = problem.scenario.goal
    assert policy.value_at(SE2(goal.x, goal.y, 0.0)) == 0.0
    start_s = policy.value_at(world.start_pose)
    assert 2.0 <= start_s <= 10.0  # 3 m at about 1 m/s, round the ring
    gait, cost = policy.decide(world.start_pose, None)
    assert gait is not None and math.isfinite(cost)
    assert policy.is_free(world.start_pose, policy.sweeps[gait])
    # inside an obstacle nothing is free: the gait whose sweep stays clearest, never arriving
    c = problem.scenario.obstacles[0]
    inside = SE2(c.x, c.y, 0.0)
    gait, cost = policy.decide(inside, None)
    assert cost == math.inf
    worst = []
    for sweep in policy.sweeps:
        xy = transform(inside, sweep.centres_m)
        worst.append(float((clearance_m(world, xy[:, 0], xy[:, 1]) - sweep.radii_m).min()))
    assert worst[gait] == max(worst) < 0


@pytest.mark.parametrize(
    "scenario, kind",
    [
        (GOAL1, mujoco.mjtGeom.mjGEOM_BOX),
        (ROOT / "scenarios/ant/goal.yaml", mujoco.mjtGeom.mjGEOM_CAPSULE),
    ],
)
def test_a_body_sweep_is_the_links_themselves_not_their_bounding_spheres(scenario, kind):
    """snake7's links are boxes (0.14 x 0.05 m, a 0.076 m bounding sphere), the Ant's legs
    capsules (0.08 m radius, spheres up to 0.36 m; its torso a 0.25 m ball): a sweep's discs
    have a link's width and half the spacing along its long axis, not the sphere's radius."""
    world = PlanningWorld(load_problem(scenario))
    model = world.model
    links = [
        g
        for g in range(model.ngeom)
        if int(model.geom_type[g]) == int(kind) and model.body_rootid[model.geom_bodyid[g]]
    ]
    assert links
    half_width = max(
        float(np.sort(model.geom_size[g][:3])[1 if kind == mujoco.mjtGeom.mjGEOM_BOX else 0])
        for g in links
    )
    sphere = max(float(model.geom_rbound[g]) for g in links)
    sweep = body_sweeps(world)[0]
    widest = math.hypot(2 * half_width, AXIS_SPACING_M / 2)  # a tilted box: two edges' shadow
    balls = [model.geom_size[g][0] for g in range(model.ngeom) if int(model.geom_type[g]) == 2]
    assert sweep.radii_m.max() <= max([widest, *balls]) < sphere
    assert sweep.radii_m.max() >= half_width


def test_the_sweep_check_leaves_out_only_cylinders_out_of_every_discs_reach():
    """The dense field's 40 cylinders: which gaits' sweeps are free from a pose is what every
    disc of every sweep against every cylinder says, though `free_controls` checks only the
    cylinders within the sweeps' reach of the pose."""
    world = PlanningWorld(load_problem(ROOT / "scenarios/hard/dense_field.yaml"))
    sweeps = body_sweeps(world)
    cx, cy, r = np.array([(c.x, c.y, c.radius_m) for c in world.scenario.obstacles]).T
    b = world.scenario.bounds
    rng = np.random.default_rng(0)
    mixed = 0
    for _ in range(40):
        pose = SE2(rng.uniform(b.xmin, b.xmax), rng.uniform(b.ymin, b.ymax), rng.uniform(-3, 3))
        brute = []
        for sweep in sweeps:
            xy = transform(pose, sweep.centres_m)
            to_cylinders = np.hypot(xy[:, :1] - cx, xy[:, 1:] - cy) - r  # (discs, cylinders)
            inside = np.minimum(
                np.minimum(xy[:, 0] - b.xmin, b.xmax - xy[:, 0]),
                np.minimum(xy[:, 1] - b.ymin, b.ymax - xy[:, 1]),
            )
            clear = np.minimum(inside, to_cylinders.min(axis=1))
            brute.append(bool((clear >= sweep.radii_m + 0.05).all()))
        got = free_controls(world, pose, sweeps, 0.05)
        assert got.tolist() == brute
        mixed += 0 < sum(brute) < len(brute)
    assert mixed >= 5  # poses where some sweeps are blocked and some free


@pytest.mark.slow
def test_the_policys_time_allowance_counts_the_first_primitive_from_rest():
    """Every SUPERball gait from rest first rolls 0.3-0.4 m backwards and faces the other way
    (the library has no from-rest row; the sweeps simulate it): the policy's expected time from
    the start is that U-turn's, far more than V at the start pose, and the run's allowance is
    twice it plus ten primitives."""
    problem = load_problem(ROOT / "scenarios/superball/goal2.yaml").with_clearance(0.1)
    world = PlanningWorld(problem)
    prepared = get_executor("policy").prepare(PlannedRun(world, []))
    policy = LatticePolicy.build(world)
    _, expected_s = policy.decide(world.start_pose, None)
    assert expected_s > 1.5 * policy.value_at(world.start_pose)
    dt = problem.controls.duration_s
    assert prepared.allowance_s == pytest.approx(2 * expected_s + 10 * dt)


def test_children_in_one_batch_are_the_edges_simulated_one_at_a_time():
    world = PlanningWorld(load_problem(GOAL1))
    physics = PhysicsPropagator(world)
    controls = world.problem.controls.controls
    picked = [0, len(controls) // 2, len(controls) - 1]
    batch = physics.children(world.start_state, picked)
    for k, edge in zip(picked, batch):
        alone = physics.propagate(world.start_pose, world.start_state, controls[k])
        assert edge.end_pose == alone.end_pose and edge.valid == alone.valid
        np.testing.assert_array_equal(edge.end_state.physics, alone.end_state.physics)
    assert physics.n_propagations == 2 * len(picked)


def test_replan_checks_its_choices_among_the_obstacles_grown_by_the_clearance_half_and_none():
    problem = load_problem(GOAL1)
    planned = PlannedRun(
        PlanningWorld(problem.with_clearance(0.1)), [], executed=problem.scenario, clearance_m=0.1
    )
    real = problem.scenario.obstacles[0].radius_m
    radii = [w.scenario.obstacles[0].radius_m for w in planned.margin_worlds()]
    assert radii == pytest.approx([real + 0.1, real + 0.05, real])
    assert len(PlannedRun(PlanningWorld(problem), []).margin_worlds()) == 1


def test_the_tracker_steers_clear_when_the_gait_toward_the_waypoint_collides():
    """snake7 0.7 m in front of a cylinder, the next waypoint straight through it: every gait
    that goes there collides in physics, and the one chosen does not."""
    problem = load_problem(GOAL1)
    world = PlanningWorld(problem)
    c = problem.scenario.obstacles[0]
    pose = SE2(c.x - c.radius_m - 0.7, c.y, 0.0)
    start = world.starting_at(
        SimState(world.simulator.placed_at(world.start_state.physics, pose), world.start_state.cpg)
    )
    physics = PhysicsPropagator(world)
    sweeps = body_sweeps(world)
    waypoints = np.array([pose.as_array(), [c.x, c.y, 0.0], [c.x + 1.0, c.y, 0.0]])
    tracker = PathTracker(world, sweeps, waypoints)
    predictor = Predictor(problem.controls, [s.from_rest for s in sweeps])
    every = list(range(len(sweeps)))
    edges = physics.children(start.start_state, every)
    assert not all(e.valid for e in edges)  # some gaits hit the cylinder

    def simulate(controls, level=0):
        return physics.children(start.start_state, controls)

    chosen = tracker.choose(pose, None, predictor, simulate)
    assert edges[chosen].valid


def test_with_no_gait_free_the_tracker_runs_the_one_free_longest_until_its_check():
    """snake7 at its start, a wall of cylinders 0.6 m ahead: every gait collides within the
    primitive, each edge says how long it stays free (its first touching step), and the
    tracker picks the longest-free gait when that lasts to the executor's first check, the
    clearest sweep otherwise."""
    base = load_problem(GOAL1).scenario
    wall = tuple(
        Cylinder(x=0.75, y=float(y), radius_m=0.15, height_m=0.5)
        for y in np.arange(-1.5, 1.51, 0.3)
    )
    problem = load_problem(dataclasses.replace(base, obstacles=wall))
    world = PlanningWorld(problem)
    physics = PhysicsPropagator(world)
    sweeps = body_sweeps(world)
    edges = physics.children(world.start_state, list(range(len(sweeps))))
    assert not any(e.valid for e in edges)
    assert all(0.25 < e.free_s < e.duration_s for e in edges)
    longest = max(e.free_s for e in edges)
    pose = world.start_pose
    waypoints = np.array([pose.as_array(), [2.0, 0.0, 0.0], [3.0, 0.0, 0.0]])
    predictor = Predictor(problem.controls, [s.from_rest for s in sweeps])

    def simulate(controls, level=0):
        return physics.children(world.start_state, controls)

    tracker = PathTracker(world, sweeps, waypoints)
    chosen = tracker.choose(pose, None, predictor, simulate, min_free_s=0.24)
    assert edges[chosen].free_s == longest and tracker.stuck
    fallback = PathTracker(world, sweeps, waypoints).choose(
        pose, None, predictor, simulate, min_free_s=2 * longest
    )
    assert fallback == clearest_control(world, pose, sweeps)


def _wall_at(x_m: float) -> PlanningWorld:
    """snake7's goal1 with a wall of cylinders across its path at x = `x_m`."""
    base = load_problem(GOAL1).scenario
    wall = tuple(
        Cylinder(x=x_m, y=float(y), radius_m=0.15, height_m=0.5) for y in np.arange(-1.5, 1.51, 0.3)
    )
    return PlanningWorld(load_problem(dataclasses.replace(base, obstacles=wall)))


def test_running_edges_on_in_one_batch_is_running_each_on_alone():
    world = _wall_at(1.1)
    physics = PhysicsPropagator(world)
    edges = physics.children(world.start_state, [2, 7, 12])
    params = np.array([world.problem.controls.controls[k].params for k in (2, 7, 12)])
    together = physics.run_on(edges, params, 48)
    for k, edge in enumerate(edges):
        alone = physics.run_on([edge], params[k : k + 1], 48)[0]
        assert alone.valid == together[k].valid
        np.testing.assert_array_equal(alone.path_xy_m, together[k].path_xy_m)
    assert together[0].path_xy_m[0] == pytest.approx(edges[0].path_xy_m[-1], abs=0.05)


def test_replan_does_not_run_a_gait_that_ends_running_into_a_wall():
    """A wall 1.1 m ahead of snake7: gait 9's first primitive (from rest) is free, but run on
    a quarter primitive more it hits the wall. A plan of gait 9 is not free that way, so
    `replan` runs a gait that has a way on."""
    world = _wall_at(1.1)
    physics = PhysicsPropagator(world)
    n = len(world.problem.controls.controls)
    edges = physics.children(world.start_state, list(range(n)))
    params = np.array([c.params for c in world.problem.controls.controls])
    ons = physics.run_on(edges, params, way_on_steps(world))
    assert edges[9].valid and not ons[9].valid
    pose = world.start_pose
    chain = [Node(0, None, None, 0.0, pose), Node(1, 0, 9, 1.0, SE2(0.5, 0.1, 0.1))]
    controller = get_executor("replan").prepare(PlannedRun(world, chain, lambda *a: None))
    first = controller.make_controller().decide(pose, 0.0)
    assert first.control != 9
    assert edges[first.control].valid and ons[first.control].valid


def test_replan_cuts_short_at_its_first_check_a_gait_chosen_free_only_until_then():
    """The wall 0.6 m ahead of snake7 again: every gait collides within the primitive, so
    `replan` runs the one free longest, and at its first check, even observed exactly where
    that simulation said, it does not carry on (the simulation collides later): a new
    decision starts a new primitive there."""
    base = load_problem(GOAL1).scenario
    wall = tuple(
        Cylinder(x=0.75, y=float(y), radius_m=0.15, height_m=0.5)
        for y in np.arange(-1.5, 1.51, 0.3)
    )
    world = PlanningWorld(load_problem(dataclasses.replace(base, obstacles=wall)))
    pose = world.start_pose
    chain = [Node(0, None, None, 0.0, pose), Node(1, 0, 7, 1.0, SE2(1.5, 0.0, 0.0))]
    controller = get_executor("replan").prepare(PlannedRun(world, chain, lambda *a: None))
    controller = controller.make_controller()
    first = controller.decide(pose, 0.0)
    assert not first.continued and not controller.running.free
    where_predicted = controller.running.ahead[controller.running.steps_run][1]
    again = controller.decide(where_predicted, first.duration_s)
    assert not again.continued


def test_a_check_within_a_primitive_cuts_short_a_gait_whose_rest_would_collide():
    """snake7 1.2 m before a cylinder: observed where its own simulation said, the running
    gait carries on for another part of the primitive; observed 0.25 m from the cylinder and
    facing it, the rest of that gait would hit it, so a new primitive starts there."""
    problem = load_problem(GOAL1)
    world = PlanningWorld(problem)
    c = problem.scenario.obstacles[0]
    pose = SE2(c.x - c.radius_m - 1.2, c.y, 0.0)
    physics = world.simulator.placed_at(world.start_state.physics, pose)
    start = world.starting_at(SimState(physics, world.start_state.cpg), pose)
    chain = [Node(0, None, None, 0.0, pose), Node(1, 0, 7, 1.0, SE2(pose.x + 0.5, c.y, 0.0))]
    prepared = get_executor("replan").prepare(PlannedRun(start, chain, lambda *a: None))
    controller = prepared.make_controller()
    first = controller.decide(pose, 0.0)
    primitive_s = problem.controls.duration_s
    assert first.control == 7 and not first.continued
    assert 0 < first.duration_s < primitive_s
    running = controller.running
    where_predicted = running.ahead[running.steps_run][1]
    as_predicted = controller.decide(where_predicted, first.duration_s)
    assert as_predicted.continued and as_predicted.control == first.control
    near = SE2(c.x - c.radius_m - 0.25, c.y, 0.0)
    placed = world.simulator.placed_at(world.start_state.physics, near)
    there = world.starting_at(SimState(placed, world.start_state.cpg), near)
    edge = PhysicsPropagator(there).propagate(near, there.start_state, problem.controls.controls[7])
    assert not edge.valid  # gait 7 from there runs into the cylinder
    cut = controller.decide(near, first.duration_s + as_predicted.duration_s)
    assert not cut.continued and cut.duration_s < primitive_s


def test_replan_checks_four_times_a_primitive_but_a_rolling_robot_once():
    from gaitplan.plan.replan import primitive_check_steps

    snake = PlanningWorld(load_problem(GOAL1))
    ball = PlanningWorld(load_problem(ROOT / "scenarios/superball/goal2.yaml"))
    steps = primitive_check_steps(snake)
    assert len(steps) == 4 and steps == tuple(sorted(steps))
    assert steps[-1] == snake.simulator.steps(snake.problem.controls.duration_s)
    assert primitive_check_steps(ball) == (ball.simulator.steps(ball.problem.controls.duration_s),)


def test_a_primitive_run_in_parts_is_the_primitive_run_whole():
    world = PlanningWorld(load_problem(GOAL1))
    params = world.problem.controls.controls[3].params
    whole, parts = RobotRun(world), RobotRun(world)
    for _ in range(2):
        whole.run(params, 1.0)
        parts.start(params, 1.0)
        for part_s in (0.24, 0.26, 0.5):
            parts.advance(part_s)
    np.testing.assert_array_equal(whole.execution().trajectory, parts.execution().trajectory)
    np.testing.assert_array_equal(whole.cpg_state, parts.cpg_state)


@pytest.mark.slow
def test_undisturbed_replan_runs_its_plan_in_checked_parts_of_each_primitive(goal1):
    open_loop = goal1.result.executed
    closed = gaitplan.solve(GOAL1, execute="replan").result.executed
    assert closed.reached_goal and closed.time_to_goal_s == open_loop.time_to_goal_s
    n = len(closed.trajectory)  # a closed-loop run stops at the check after it arrives
    assert n <= len(open_loop.trajectory)
    np.testing.assert_array_equal(closed.trajectory, open_loop.trajectory[:n])
    primitive_s = goal1.controls.duration_s
    started = [d.time_s for d in closed.decisions if not d.continued]
    assert started == pytest.approx([primitive_s * k for k in range(len(started))], abs=1e-6)
    assert any(d.continued for d in closed.decisions)


@pytest.mark.slow
def test_replan_with_clearance_arrives_where_open_loop_collides():
    """Real physics, moderate disturbance, the same three drawn worlds for both executors."""
    kwargs = {"disturb": "moderate", "draws": 3, "seed": 0}
    open_loop = gaitplan.solve(GOAL1, **kwargs).result
    closed = gaitplan.solve(GOAL1, execute="replan", clearance_m=0.1, **kwargs).result
    # replan's re-plans run against a wall-clock budget, so the closed-loop count depends a little
    # on the machine's speed; the open-loop one does not
    assert closed.draws_reached >= 2 and closed.draws_reached >= open_loop.draws_reached
    for ex in closed.executions:
        assert ex.decisions and all(d.latency_s >= 0 for d in ex.decisions)
        if ex.reached_goal:
            assert not ex.collided and ex.time_to_goal_s is not None


@pytest.mark.slow
def test_a_closed_loop_recording_shows_observed_and_true_poses(tmp_path):
    from gaitplan.viz.readback import read_recording

    solution = gaitplan.solve(GOAL8, execute="policy", disturb="mild", draws=1)
    path = gaitplan.write_recording(solution, tmp_path / "r.rrd")
    entities = read_recording(path)
    assert "/world/decisions/observed" in entities and "/world/decisions/true" in entities


# ---------------------------------------------------------------- the robustness benchmark


def test_wilson_interval_holds_the_rate_and_matches_the_closed_form_at_zero():
    z = 1.6448536269514722
    lo, hi = wilson_interval(0, 20)
    assert lo == 0.0 and hi == pytest.approx(z * z / (20 + z * z))
    lo, hi = wilson_interval(10, 20)
    assert lo < 0.5 < hi and 0.5 - lo == pytest.approx(hi - 0.5)
    assert wilson_interval(20, 20)[1] == 1.0


@pytest.mark.slow
def test_robustness_writes_one_row_per_draw_and_resumes_without_rerunning(tmp_path):
    out = tmp_path / "rob"
    rows = gaitplan.robustness([GOAL8], "open-loop,policy", "none,mild", out, draws=2, workers=1)
    assert len(rows) == 2 * (1 + 2)  # none: one draw stands for all
    text = (out / "results.csv").read_text().splitlines()
    assert len(text) == 1 + len(rows) and text[0].startswith("scenario,robot,executor")
    table = (out / "table.md").read_text()
    assert "90 % CI" in table and "| snake7 | policy | mild |" in table
    cells = sorted((out / "cells").iterdir())
    stamps = [p.stat().st_mtime_ns for p in cells]
    again = gaitplan.robustness([GOAL8], "open-loop,policy", "none,mild", out, draws=2, workers=1)
    assert again == rows and [p.stat().st_mtime_ns for p in cells] == stamps


@pytest.mark.slow
def test_when_no_plan_keeps_the_clearance_the_planner_keeps_half_and_says_so():
    trap = ROOT / "scenarios" / "hard" / "trap.yaml"  # no plan 0.1 m clear of its cylinders
    result = gaitplan.solve(trap, clearance_m=0.1).result
    assert result.plan and result.status == "solved"
    assert (result.clearance_m, result.requested_clearance_m) == (0.05, 0.1)
    out = result.to_dict()
    assert (out["clearance_m"], out["requested_clearance_m"]) == (0.05, 0.1)
    text = solve_text(result, load_problem(trap).scenario.goal)
    assert "planned 0.05 m clear of the obstacles: no plan kept 0.1 m" in text


def test_a_primitive_simulated_before_it_ran_corrects_against_its_simulation():
    """`replan` simulates every gait it runs: the residual it learns is the observed motion
    against that simulation, not against the library's steady-state expectation."""
    from gaitplan.plan.adapt import NOISE_SIGMA, PRIOR_SIGMA, PerGaitCorrection

    controls = load_problem(GOAL1).controls
    n = len(controls.controls)
    library = Predictor(controls, [SE2(0.0, 0.0, 0.0)] * n, PerGaitCorrection(n))
    simulated = Predictor(controls, [SE2(0.0, 0.0, 0.0)] * n, PerGaitCorrection(n))
    observed = SE2(0.1, 0.0, 0.0)
    library.learn(3, 3, observed)
    error_m = simulated.learn(3, 3, observed, simulated=SE2(0.3, 0.0, 0.0))
    shrink = 1 + (NOISE_SIGMA[0] / PRIOR_SIGMA[0]) ** 2
    expected_x = controls.expected_delta(controls.controls[3], 3).x
    assert library.model.correction(3)[0] == pytest.approx((0.1 - expected_x) / shrink)
    assert simulated.model.correction(3)[0] == pytest.approx(-0.2 / shrink)
    assert error_m == pytest.approx(0.2)


def test_an_adapting_replan_searches_over_the_corrected_motions():
    problem = load_problem(GOAL1)
    world = PlanningWorld(problem)
    control = problem.controls.controls[0]
    nominal = ExpectedPropagator(problem, world).propagate(world.start_pose, None, control)
    slower = SE2(0.5 * control.expected_delta.x, 0.0, 0.0)
    corrected = ExpectedPropagator(problem, world, lambda c: slower).propagate(
        world.start_pose, None, control
    )
    assert nominal.end_pose == world.start_pose.compose(control.expected_delta)
    assert corrected.end_pose == world.start_pose.compose(slower)


def test_solve_records_where_asked_and_never_over_its_own_scenario(tmp_path):
    rrd = tmp_path / "goal1.rrd"
    gaitplan.solve(GOAL1, record=rrd)
    assert rrd.stat().st_size > 0
    copy = tmp_path / "goal1.yaml"
    copy.write_text(GOAL1.read_text().replace("../libraries", str(ROOT / "libraries")))
    before = copy.read_text()
    with pytest.raises(gaitplan.InputError, match="record"):
        gaitplan.solve(copy, record=copy)
    assert copy.read_text() == before


# ---------------------------------------------------------------- the builder's archive


def test_an_adapter_with_the_archive_adds_spread_stable_gaits_of_each_bin():
    from gaitplan.library.archive import load_archive
    from gaitplan.plan.controls import ARCHIVE_MIN_SPREAD, with_archive_gaits

    problem = load_problem(ROOT / "scenarios" / "hexapod" / "goal.yaml")
    library = problem.controls
    archive = load_archive(library.archive_path, problem.robot)
    extended = with_archive_gaits(library, archive, problem.robot, per_bin=2)
    n = len(library)
    assert extended.controls[:n] == library.controls  # the plan's gaits keep their indices
    assert len(extended) == 3 * n
    low, high = np.asarray(problem.robot.lower_bounds), np.asarray(problem.robot.upper_bounds)
    by_params = {o.params: o for o in archive.outcomes}
    for k, gait in enumerate(library.controls):
        bin_gaits = [gait] + [
            c for c in extended.controls[n:] if by_params[tuple(c.params)].bin == k
        ]
        assert len(bin_gaits) == 3
        assert all(by_params[tuple(c.params)].stable for c in bin_gaits)
        unit = [(np.asarray(c.params) - low) / (high - low) for c in bin_gaits]
        spreads = [np.linalg.norm(a - b) for i, a in enumerate(unit) for b in unit[i + 1 :]]
        assert min(spreads) >= ARCHIVE_MIN_SPREAD
    extra = extended.controls[n]
    assert extended.expected_delta(extra, 0) == extra.expected_delta  # no pair row: steady
    assert extended.expected_delta(extra, None) == extra.expected_delta


def test_adapting_over_the_archive_without_one_is_a_one_line_error(tmp_path):
    out = _cli("solve", str(GOAL1), "--execute", "replan", "--adapt", "gp+archive", cwd=tmp_path)
    assert out.returncode == 1
    assert out.stderr.count("\n") == 1 and "no archive beside it" in out.stderr
    assert not any(tmp_path.iterdir())  # no recording


def test_an_archive_of_another_build_is_refused(tmp_path):
    import json
    import shutil

    from gaitplan.errors import InputError
    from gaitplan.library.archive import load_archive
    from gaitplan.plan.controls import with_archive_gaits

    hexapod = ROOT / "scenarios" / "hexapod" / "goal.yaml"
    library = json.loads((ROOT / "libraries" / "hexapod_boknn.json").read_text())
    library["gaits"][0]["params"][0] *= 0.99  # a gait this archive never saw
    (tmp_path / "other.json").write_text(json.dumps(library))
    shutil.copy(ROOT / "libraries" / "hexapod_boknn.archive.json", tmp_path / "other.archive.json")
    problem = load_problem(hexapod, library_path=tmp_path / "other.json")
    archive = load_archive(problem.controls.archive_path, problem.robot)
    with pytest.raises(InputError, match="not of the build of library"):
        with_archive_gaits(problem.controls, archive, problem.robot)
