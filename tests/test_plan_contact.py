"""Obstacle contact is any part of the robot touching an obstacle, for the planner's sensor and
for the executor alike: SUPERball's six rods are separate free bodies, not one subtree."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from gaitplan.evaluate.simulator import STATE_SPEC, TOUCH_SENSOR
from gaitplan.plan import PlanningProblem, PlanningWorld, library_controls, load_scenario


@pytest.fixture(scope="module")
def superball_world():
    scenario = load_scenario("scenarios/superball/goal1.yaml")  # ring of 8 boulders at 4 m
    return PlanningWorld(PlanningProblem.of(scenario, library_controls(scenario, None)))


def _first_touch(world, direction_rad: float):
    """The robot slid rigidly from its start towards the boulder on `direction_rad` until it first
    touches it (MuJoCo's contact list): (sensor value, the executor's verdict, names of the robot
    bodies in contact)."""
    model = world.model
    sensor = model.sensor_adr[model.sensor(TOUCH_SENSOR).id]
    obstacle_body = model.body("obstacles").id
    obstacles = {g for g in range(model.ngeom) if model.geom_bodyid[g] == obstacle_body}
    free_joints = [j for j in range(model.njnt) if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE]
    for shift_m in np.arange(2.0, 4.0, 0.01):
        data = mujoco.MjData(model)
        mujoco.mj_setState(model, data, world.start_state.physics, STATE_SPEC)
        for j in free_joints:
            adr = model.jnt_qposadr[j]
            data.qpos[adr : adr + 2] += shift_m * np.array(
                [math.cos(direction_rad), math.sin(direction_rad)]
            )
        mujoco.mj_forward(model, data)
        touching = set()
        for i in range(data.ncon):
            c = data.contact[i]
            if (c.geom1 in obstacles) != (c.geom2 in obstacles):
                other = c.geom2 if c.geom1 in obstacles else c.geom1
                touching.add(model.body(model.geom_bodyid[other]).name)
        if touching:
            return data.sensordata[sensor], world.simulator.touches_obstacle(data), touching
    raise AssertionError(f"no contact towards {direction_rad} rad")


def test_a_touch_by_any_rod_counts_for_the_planner_and_the_executor(superball_world):
    touches = [_first_touch(superball_world, math.radians(45.0 * k)) for k in range(8)]
    for sensor_value, executor_says, _ in touches:
        assert sensor_value > 0 and executor_says
    # at least one first touch is by rods other than rod0 alone, which the first reference
    # body's subtree (what both checked before) did not see
    assert any("rod0" not in rods for _, _, rods in touches)
