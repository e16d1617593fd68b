"""Every robot is placed at the scenario's start and collides with the planner's obstacles,
whatever its root (free joints, a planar slide-slide-hinge root, several free bodies) and its
geoms' contype/conaffinity (Gymnasium's Swimmer: all zero)."""

from __future__ import annotations

import json
from pathlib import Path

import mujoco
import numpy as np
import pytest
from click.testing import CliRunner

from gaitplan.cli import main
from gaitplan.errors import InputError
from gaitplan.evaluate import STATE_SPEC, RobotSimulator
from gaitplan.evaluate.simulator import robot_geoms
from gaitplan.geometry import SE2
from gaitplan.plan import PlanningProblem, PlanningWorld
from gaitplan.plan.controls import Control, ControlSet
from gaitplan.plan.execute import execute_plan
from gaitplan.plan.scenario import Bounds, Cylinder, Goal, Scenario
from gaitplan.robots import get_robot
from gaitplan.robots.file import load_robot_file

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = [
    "snake7",
    "superball",
    str(ROOT / "scenarios" / "ant" / "robot.yaml"),
    str(ROOT / "scenarios" / "swimmer" / "robot.yaml"),
    str(ROOT / "scenarios" / "hexapod" / "robot.yaml"),
]
START = SE2(1.5, -2.0, 2.0)


def _problem(spec, obstacles=(), goal: Goal | None = None) -> PlanningProblem:
    scenario = Scenario(
        name="t",
        robot=spec.reference,
        library_path=None,
        start=START,
        goal=Goal(50.0, 50.0, 0.5) if goal is None else goal,
        bounds=Bounds(-60.0, 60.0, -60.0, 60.0),
        obstacles=tuple(obstacles),
    )
    default = Control(0, "default", spec.default_params, None)
    return PlanningProblem(scenario, spec, ControlSet("default", (default,), 1.0))


@pytest.mark.parametrize("robot", SHIPPED)
def test_every_robot_geom_collides_with_an_obstacle_placed_on_it(robot):
    spec = get_robot(robot)
    free = PlanningWorld(_problem(spec))
    data = mujoco.MjData(free.model)
    mujoco.mj_setState(free.model, data, free.start_state.physics, STATE_SPEC)
    mujoco.mj_forward(free.model, data)
    geoms = robot_geoms(free.model, free.simulator.roots)
    top_m = float(data.geom_xpos[geoms, 2].max()) + 1.0
    posts = [Cylinder(*data.geom_xpos[g, :2], 0.01, top_m) for g in geoms]
    world = PlanningWorld(_problem(spec, posts))
    model = world.model
    data = mujoco.MjData(model)
    mujoco.mj_setState(model, data, world.start_state.physics, STATE_SPEC)
    mujoco.mj_forward(model, data)
    assert world.simulator.touches_obstacle(data)
    obstacle_body = model.body("obstacles").id
    touching = set()
    for c in data.contact[: data.ncon]:
        bodies = model.geom_bodyid[[c.geom1, c.geom2]]
        if (bodies == obstacle_body).sum() == 1:
            touching.add(int(c.geom1 if bodies[1] == obstacle_body else c.geom2))
    assert touching == set(int(g) for g in geoms)


def test_the_swimmer_driven_through_a_cylinder_collides_and_does_not_reach():
    spec = get_robot(SHIPPED[3])
    heading = np.array([np.cos(START.theta), np.sin(START.theta)])
    ahead = np.array([START.x, START.y]) + 2.5 * heading
    beyond = np.array([START.x, START.y]) + 4.0 * heading
    # a post 2.5 m straight ahead, the goal 1.5 m behind it: the default gait swims through
    world = PlanningWorld(_problem(spec, [Cylinder(*ahead, 0.3, 1.0)], Goal(*beyond, 1.0)))
    assert "contype bit" in world.obstacle_contacts
    executed = execute_plan(world, [(0, 1.0)] * 40)
    assert executed.collided and not executed.reached_goal
    # without the post the same run reaches that goal: the post is what stops it
    clear = PlanningWorld(_problem(spec, [], Goal(*beyond, 1.0)))
    assert execute_plan(clear, [(0, 1.0)] * 40).reached_goal


@pytest.mark.parametrize("robot", SHIPPED)
def test_the_executed_trajectory_starts_at_the_scenario_start(robot):
    spec = get_robot(robot)
    world = PlanningWorld(_problem(spec))
    executed = execute_plan(world, [(0, 1.0)])
    x, y, theta = executed.trajectory[0]
    assert np.hypot(x - START.x, y - START.y) < 1e-6
    if spec.heading_kind.value == "body-axes":  # a travel-direction heading needs motion
        assert abs(np.angle(np.exp(1j * (theta - START.theta)))) < 1e-6


def _swimmer_variant(tmp_path: Path, edit) -> Path:
    """The Swimmer's robot file on an MJCF edited by `edit(text)`."""
    from importlib import resources

    text = resources.files("gymnasium").joinpath("envs/mujoco/assets/swimmer.xml").read_text()
    (tmp_path / "swimmer.xml").write_text(edit(text))
    raw = (ROOT / "scenarios" / "swimmer" / "robot.yaml").read_text()
    raw = raw.replace(
        "mjcf:\n  package: gymnasium\n  resource: envs/mujoco/assets/swimmer.xml",
        "mjcf: swimmer.xml",
    )
    raw = raw.replace("name: swimmer", "name: swimmer-variant")
    (tmp_path / "robot.yaml").write_text(raw)
    return tmp_path / "robot.yaml"


def test_a_planar_root_with_the_hinge_first_and_a_turned_body_is_placed_rigidly(tmp_path):
    def hinge_first(text: str) -> str:
        hinge = '<joint axis="0 0 1" name="free_body_rot" pos="0 0 0" type="hinge"/>'
        text = text.replace(hinge, "")
        text = text.replace(
            '<joint axis="1 0 0" name="slider1"', hinge + '<joint axis="1 0 0" name="slider1"'
        )
        return text.replace(
            '<body name="torso" pos="0 0 0">', '<body name="torso" pos="0.3 0.2 0" euler="0 0 40">'
        )

    spec = load_robot_file(_swimmer_variant(tmp_path, hinge_first))
    sim = RobotSimulator(spec)
    moving = sim.rollout(sim.rest_state, sim.cpg.initial_state()[None], spec.default_params, 300)
    before = moving.physics_state[0]
    after = sim.placed_at(before, START)
    pose = sim.pose_of(after)
    assert np.allclose([pose.x, pose.y, pose.theta], [START.x, START.y, START.theta], atol=1e-9)
    old, new = (_bodies_xy_and_velocity(sim.model, s) for s in (before, after))
    start = sim.pose_of(before)
    c, s = np.cos(START.theta - start.theta), np.sin(START.theta - start.theta)
    rot = np.array([[c, -s], [s, c]])
    moved = (old[0] - [start.x, start.y]) @ rot.T + [START.x, START.y]
    assert np.allclose(moved, new[0], atol=1e-9)  # every body, rigidly
    assert np.allclose(old[1] @ rot.T, new[1], atol=1e-9)  # velocities turned with them


def _bodies_xy_and_velocity(model, state):
    data = mujoco.MjData(model)
    mujoco.mj_setState(model, data, state, STATE_SPEC)
    mujoco.mj_forward(model, data)
    velocity = np.zeros((model.nbody - 1, 6))
    for b in range(1, model.nbody):
        mujoco.mj_objectVelocity(model, data, mujoco.mjtObj.mjOBJ_BODY, b, velocity[b - 1], 0)
    return data.xpos[1:, :2].copy(), velocity[:, 3:5]


@pytest.mark.parametrize(
    ("edit", "named"),
    [
        (
            lambda t: t.replace(
                'type="slide"/>\n      <joint axis="0 1 0" name="slider2" pos="0 0 0" type="slide"/>',
                'type="slide"/>',
            ),
            "slider1, free_body_rot",
        ),
        (
            lambda t: t.replace(
                '<joint axis="0 1 0" name="slider2"', '<joint axis="0 0 1" name="slider2"'
            ),
            "slider1, slider2, free_body_rot",
        ),
        (
            lambda t: t.replace(
                '<joint axis="0 0 1" name="free_body_rot"',
                '<joint axis="1 0 0" name="free_body_rot"',
            ),
            "slider1, slider2, free_body_rot",
        ),
    ],
    ids=["one-slide", "slide-along-z", "hinge-about-x"],
)
def test_a_root_that_cannot_be_placed_is_refused_at_load_naming_its_joints(tmp_path, edit, named):
    with pytest.raises(InputError, match=f"joints {named}, which cannot be placed") as info:
        load_robot_file(_swimmer_variant(tmp_path, edit))
    assert "\n" not in str(info.value)


@pytest.mark.slow
@pytest.mark.parametrize("robot", ["swimmer", "hexapod"])
def test_the_new_robots_solve_their_goal_scenarios_in_mujoco(tmp_path, robot):
    out = tmp_path / "result.json"
    scenario = ROOT / "scenarios" / robot / "goal.yaml"
    result = CliRunner().invoke(
        main, ["solve", str(scenario), "--rrd", str(tmp_path / "a.rrd"), "--out", str(out)]
    )
    assert result.exit_code == 0, result.output
    answer = json.loads(out.read_text())
    executed = answer["executed"]
    assert executed["reached_goal"] and not executed["collided"]
    x, y, _ = executed["trajectory"][0]
    assert abs(x) < 1e-4 and abs(y) < 1e-4  # from the scenario's start (0, 0)
    # the Swimmer's geoms were made to collide with the posts, and the result says so
    assert ("obstacle_contacts" in answer) == (robot == "swimmer")
