"""Worlds in simulation: gravity changes forces and gaits, terrain settles robots, seeds repeat."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from gaitplan.evaluate import STATE_SPEC, Evaluator, RobotSimulator
from gaitplan.geometry import SE2
from gaitplan.robots import get_robot
from gaitplan.worlds import load_world, world_from_dict

# Coarse cells: SUPERball's 1.6 m rods collide with every heightfield cell under them.
ROUGH = world_from_dict(
    {"terrain": {"amplitude_m": 0.05, "wavelength_m": 1.0, "size_m": 10.0, "resolution_m": 0.2}},
    "rough.yaml",
)


def _data_at(sim: RobotSimulator, state: np.ndarray) -> mujoco.MjData:
    data = mujoco.MjData(sim.model)
    mujoco.mj_setState(sim.model, data, state, STATE_SPEC)
    mujoco.mj_forward(sim.model, data)
    return data


def _floor_normal_force_n(sim: RobotSimulator, state: np.ndarray) -> float:
    """Sum of the normal forces of every contact with the floor, N."""
    data = _data_at(sim, state)
    floor = sim.model.geom("floor").id
    force, total = np.zeros(6), 0.0
    for i in range(data.ncon):
        if floor in (data.contact[i].geom1, data.contact[i].geom2):
            mujoco.mj_contactForce(sim.model, data, i, force)
            total += force[0]
    return total


@pytest.mark.slow
@pytest.mark.parametrize("robot", ["snake7", "superball"])
def test_moon_gravity_lowers_the_settled_contact_forces(robot):
    spec = get_robot(robot)
    earth = RobotSimulator(spec)
    moon = RobotSimulator(spec, world=load_world("moon"))
    f_earth = _floor_normal_force_n(earth, earth.rest_state)
    f_moon = _floor_normal_force_n(moon, moon.rest_state)
    assert f_earth > 0
    # measured: snake7 16.0 -> 2.65 N (the ratio of the gravities); superball 358 -> 264 N
    # (its cables' pretension presses the rods' ends into the floor whatever the gravity)
    assert f_moon < 0.85 * f_earth


@pytest.mark.slow
def test_moon_gravity_slows_snake7s_default_gait():
    spec = get_robot("snake7")
    earth = Evaluator(spec).evaluate(spec.default_params, seed=0)
    moon = Evaluator(spec, world=load_world("moon")).evaluate(spec.default_params, seed=0)
    # measured 0.66 m/s on Earth, 0.33 m/s on the Moon: less weight, less lateral grip
    assert earth.stable and moon.stable
    assert moon.forward_velocity_m_s < 0.7 * earth.forward_velocity_m_s


def _penetration_m(sim: RobotSimulator, state: np.ndarray) -> float:
    """Deepest contact penetration in a state (0 if none), m."""
    data = _data_at(sim, state)
    return max([0.0] + [-float(data.contact[i].dist) for i in range(data.ncon)])


@pytest.mark.slow
@pytest.mark.parametrize("robot", ["snake7", "superball"])
def test_a_heightfield_settles_the_robot_without_interpenetration(robot):
    sim = RobotSimulator(get_robot(robot), world=ROUGH)
    state = sim.rest_state
    data = _data_at(sim, state)
    floor = sim.model.geom("floor").id
    on_floor = [
        i for i in range(data.ncon) if floor in (data.contact[i].geom1, data.contact[i].geom2)
    ]
    assert on_floor, "the robot should rest on the terrain"
    assert _penetration_m(sim, state) < 0.005
    m = sim.model
    free = [m.jnt_dofadr[j] for j in range(m.njnt) if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE]
    linear = np.concatenate([data.qvel[a : a + 3] for a in free])
    assert float(np.abs(linear).max()) < 0.1  # landed (a drop of 5 cm lands at 1 m/s)
    # Moved to where the ground is elsewhere, it is lifted clear of it.
    placed = sim.placed_at(state, SE2(2.3, -1.7, 1.0))
    assert _penetration_m(sim, placed) < 0.005
    assert sim.pose_of(placed).x == pytest.approx(2.3, abs=1e-6)


@pytest.mark.slow
@pytest.mark.parametrize("world", [None, load_world("moon"), load_world("mars"), ROUGH])
def test_the_same_seed_gives_the_same_outcome_in_every_world(world):
    spec = get_robot("snake7")
    params = spec.default_params
    first = Evaluator(spec, world=world).evaluate(params, seed=7)
    again = Evaluator(spec, world=world).evaluate(params, seed=7)
    assert first == again
    other = Evaluator(spec, world=world).evaluate(params, seed=8)
    assert other.forward_velocity_m_s != first.forward_velocity_m_s


@pytest.mark.slow
def test_earth_world_simulates_exactly_like_no_world():
    spec = get_robot("snake7")
    plain = Evaluator(spec).evaluate(spec.default_params, seed=3)
    earth = Evaluator(spec, world=load_world("earth")).evaluate(spec.default_params, seed=3)
    assert plain == earth


def test_placing_a_rolling_robot_rotates_it_by_the_heading_it_was_known_to_have():
    """A travel-direction robot's heading is not in one state (`pose_of` reads 0): given the
    pose its path gave, `placed_at` turns it by the difference, about its reference point."""
    sim = RobotSimulator(get_robot("superball"))
    rest = sim.rest_state
    here = sim.pose_of(rest)
    assert here.theta == 0.0

    def rod_offsets(state):
        model = sim.model
        data = mujoco.MjData(model)
        mujoco.mj_setState(model, data, state, STATE_SPEC)
        mujoco.mj_kinematics(model, data)
        pose = sim.pose_of(state)
        rods = [model.body(b).id for b in sim.spec.reference_bodies]
        return data.xpos[rods, :2] - [pose.x, pose.y], pose

    before, _ = rod_offsets(rest)
    target = SE2(1.0, 2.0, 0.5)
    known = SE2(here.x, here.y, 0.2)  # as if its path said it rolls 0.2 rad left of x
    after, pose = rod_offsets(sim.placed_at(rest, target, current=known))
    assert (pose.x, pose.y) == pytest.approx((1.0, 2.0), abs=1e-9)
    c, s = np.cos(0.3), np.sin(0.3)
    np.testing.assert_allclose(after, before @ np.array([[c, s], [-s, c]]), atol=1e-9)
