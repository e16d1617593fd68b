from __future__ import annotations

import numpy as np

from gaitplan.cpg import SnakeCPG

DT = 0.005


def default_params(**overrides):
    p = dict(
        nu=1.0,
        dphi=-np.pi / 3,
        A_L=0.3,
        A_R=0.1,
        alpha=0.2,
        dphi_grad=0.0,
        bias=0.0,
        lr_phase=0.0,
        head_gain=1.0,
    )
    p.update(overrides)
    return np.array([p[n] for n in SnakeCPG.param_names])


def test_limit_cycle_matches_thesis_formula():
    """φ_k∞(t) = α_k (A_L − A_R + (A_L + A_R) cos(2πνt + kΔφ + φ0)) once the network locks."""
    cpg = SnakeCPG()
    p = default_params()
    nu, dphi, a_l, a_r, alpha = p[:5]
    setpoints, _ = cpg.run(cpg.initial_state(), p, 2000, DT)
    t = np.arange(2000) * DT
    k = np.arange(6)
    gain = 1 + alpha * (2 * k / 5 - 1)
    late = t > 6.0
    # recover φ0 from joint 0 by least squares, then compare every joint with the formula
    w = 2 * np.pi * nu * t[late]
    basis = np.column_stack([np.cos(w), -np.sin(w)])
    c, s = np.linalg.lstsq(basis, setpoints[0, late, 0] / gain[0] - (a_l - a_r), rcond=None)[0]
    phase0 = np.arctan2(s, c)
    expected = gain * (
        a_l - a_r + (a_l + a_r) * np.cos(2 * np.pi * nu * t[late, None] + k * dphi + phase0)
    )
    assert np.abs(setpoints[0, late] - expected).max() < 1e-4


def test_split_run_equals_one_run():
    cpg = SnakeCPG()
    p = default_params()
    whole, final = cpg.run(cpg.initial_state(), p, 1200, DT)
    first, mid = cpg.run(cpg.initial_state(), p, 500, DT)
    second, final2 = cpg.run(mid, p, 700, DT)
    # the RK4 grid restarts at the split, so agreement is to integration accuracy (rad)
    assert np.abs(np.concatenate([first, second], axis=1) - whole).max() < 1e-5
    assert np.abs(final2 - final).max() < 1e-5


def test_parameter_change_mid_run_is_smooth_and_converges():
    cpg = SnakeCPG()
    a, b = default_params(), default_params(nu=1.5, A_L=0.1, A_R=0.35, dphi=-0.6)
    first, mid = cpg.run(cpg.initial_state(), a, 1200, DT)
    second, _ = cpg.run(mid, b, 1200, DT)
    joined = np.concatenate([first, second], axis=1)[0]
    # setpoint changes per step stay small (no jump at the switch)
    assert np.abs(np.diff(joined, axis=0)).max() < 0.05
    # and the new gait's limit cycle is reached: amplitude spread matches the new A_L + A_R
    late = second[0, -400:, 0]
    gain0 = 1 + 0.2 * (-1)
    assert abs((late.max() - late.min()) / 2 - gain0 * (0.1 + 0.35)) < 5e-3


def test_zero_amplitude_gives_zero_setpoints():
    cpg = SnakeCPG()
    setpoints, _ = cpg.run(cpg.initial_state(), default_params(A_L=0.0, A_R=0.0), 400, DT)
    assert np.abs(setpoints).max() == 0.0


def test_batch_rows_are_independent():
    cpg = SnakeCPG()
    p = np.stack([default_params(), default_params(nu=0.5)])
    s0 = np.stack([cpg.initial_state()] * 2)
    batch, _ = cpg.run(s0, p, 600, DT)
    single, _ = cpg.run(cpg.initial_state(), p[1], 600, DT)
    assert np.abs(batch[1] - single[0]).max() < 1e-9
