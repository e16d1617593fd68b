"""The snake really slithers: direction, steering and speed respond to the CPG as physics says."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from gaitplan.evaluate import Evaluator, RobotSimulator


def with_params(spec, **values):
    return spec.params_from_mapping(values)


@pytest.fixture(scope="module")
def outcomes(snake7, snake_evaluator):
    cases = {
        "default": with_params(snake7),
        "reversed": with_params(snake7, dphi=-snake7.default_params[1]),
        "left_strong": with_params(snake7, A_L=0.35, A_R=0.15),
        "right_strong": with_params(snake7, A_L=0.15, A_R=0.35),
        "equal": with_params(snake7, A_L=0.3, A_R=0.3),
        "nu_0.5": with_params(snake7, nu=0.5),
        "nu_1.5": with_params(snake7, nu=1.5),
    }
    results = snake_evaluator.evaluate_batch(np.stack(list(cases.values())), [0] * len(cases))
    return dict(zip(cases, results))


@pytest.mark.slow
def test_default_gait_moves_forward_and_is_stable(outcomes):
    o = outcomes["default"]
    assert o.forward_velocity_m_s >= 0.2
    assert o.stable and not o.diverged and not o.tipped
    assert o.transition.dx_m > 0.15  # one-second primitive moves it forward in its own frame


def test_reversing_dphi_reverses_travel(outcomes):
    assert outcomes["default"].forward_velocity_m_s > 0.2
    assert outcomes["reversed"].forward_velocity_m_s < -0.2
    assert outcomes["reversed"].transition.dx_m < 0


def test_swapping_amplitudes_flips_yaw(outcomes):
    left, right = outcomes["left_strong"].yaw_rate_deg_s, outcomes["right_strong"].yaw_rate_deg_s
    assert abs(left) > 10
    assert np.sign(left) == -np.sign(right)
    assert abs(abs(left) - abs(right)) <= 0.2 * max(abs(left), abs(right))


def test_equal_amplitudes_go_straight(outcomes):
    assert abs(outcomes["equal"].yaw_rate_deg_s) < 3.0
    assert abs(outcomes["default"].yaw_rate_deg_s) < 3.0


def test_speed_rises_with_frequency(outcomes):
    v = [outcomes[k].forward_velocity_m_s for k in ("nu_0.5", "default", "nu_1.5")]
    assert v[0] < v[1] < v[2]


def test_stable_gait_lands_in_its_bin(snake7, outcomes):
    o = outcomes["left_strong"]
    assert o.stable
    lo, hi = snake7.yaw_rate_bin_edges_deg_s[o.bin], snake7.yaw_rate_bin_edges_deg_s[o.bin + 1]
    assert lo <= o.yaw_rate_deg_s < hi


@pytest.mark.slow
def test_same_seed_is_bit_identical_and_seed_matters(snake7, snake_evaluator):
    p = with_params(snake7, A_L=0.3, A_R=0.2)
    a, b, c = snake_evaluator.evaluate_batch(np.stack([p, p, p]), [3, 3, 4])
    assert a.to_dict() == b.to_dict()
    assert a.to_dict() != c.to_dict()


def test_blow_up_is_an_outcome_not_an_exception(snake7, tmp_path, monkeypatch):
    """Gains 10^4 times too stiff with explicit Euler: MuJoCo diverges; we report it."""
    monkeypatch.chdir(tmp_path)  # MuJoCo writes MUJOCO_LOG.TXT into the working directory
    model = snake7.load_model()
    model.actuator_gainprm[:, 0] *= 1e4
    model.actuator_biasprm[:, 1] *= 1e4
    model.actuator_forcerange[:] *= 1e6
    model.opt.integrator = mujoco.mjtIntegrator.mjINT_EULER
    evaluator = Evaluator(snake7, simulator=RobotSimulator(snake7, model=model))
    o = evaluator.evaluate(snake7.default_params)
    assert o.diverged and not o.stable and o.bin is None


def test_rest_state_is_settled_on_the_wheels(snake7):
    sim = RobotSimulator(snake7)
    data = mujoco.MjData(sim.model)
    mujoco.mj_setState(sim.model, data, sim.rest_state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    mujoco.mj_forward(sim.model, data)
    assert np.abs(data.qvel).max() < 1e-2
    wheel_radius = 0.025
    for i in range(7):
        assert abs(data.body(f"link{i}").xpos[2] - wheel_radius) < 2e-3
