"""SUPERball CPG (thesis §3.2): ring chain locks at Δφ, side pair anti-phase at 3ν."""

from __future__ import annotations

import numpy as np

from gaitplan.cpg import SuperballCPG, make_cpg
from gaitplan.robots import get_robot

DT = 0.01


def superball_cpg() -> SuperballCPG:
    return make_cpg(get_robot("superball"))


def test_the_rest_length_is_the_model_s_the_design_number_made_the_mjcf_with():
    """ℓ0 comes from the MJCF (the top of the cables' ctrlrange), which superball_mjcf.py
    writes from the design number: one home, read twice."""
    from gaitplan.robots.superball import CABLE_REST_LENGTH_M

    cpg = superball_cpg()
    assert isinstance(cpg, SuperballCPG) and cpg.rest_length_m == CABLE_REST_LENGTH_M
    assert np.array_equal(cpg.rest_setpoints(), np.full(12, CABLE_REST_LENGTH_M))


def test_limit_cycle_is_the_documented_rest_length_law():
    """ℓ_ring,k = ℓ0 − A_C (1 + cos(2πνt + kΔφ + φ0)); ℓ_left/right at 3ν, in anti-phase."""
    cpg = superball_cpg()
    nu, dphi, a_l, a_c, a_r = 0.4, 0.9, 0.12, 0.2, 0.07
    p = np.array([nu, dphi, a_l, a_c, a_r])
    lengths, _ = cpg.run(cpg.initial_state(np.random.default_rng(1)), p, 1600, DT)
    t = np.arange(1600) * DT
    late = t > 8.0
    l0 = cpg.rest_length_m

    def fit_phase(signal, amplitude, freq):
        w = 2 * np.pi * freq * t[late]
        basis = np.column_stack([np.cos(w), -np.sin(w)])
        c, s = np.linalg.lstsq(basis, (l0 - signal[late]) / amplitude - 1.0, rcond=None)[0]
        return np.arctan2(s, c), np.hypot(c, s)

    phi0, unit = fit_phase(lengths[0, :, 0], a_c, nu)
    assert abs(unit - 1.0) < 1e-3
    for k in range(6):
        expected = l0 - a_c * (1 + np.cos(2 * np.pi * nu * t[late] + k * dphi + phi0))
        assert np.abs(lengths[0, late, k] - expected).max() < 2e-3
    left, unit_l = fit_phase(lengths[0, :, 6], a_l, 3 * nu)
    right, unit_r = fit_phase(lengths[0, :, 9], a_r, 3 * nu)
    assert abs(unit_l - 1.0) < 1e-3 and abs(unit_r - 1.0) < 1e-3
    assert abs(np.angle(np.exp(1j * (right - left - np.pi)))) < 1e-2
    # a triangle's three cables are driven alike
    assert np.array_equal(lengths[0, :, 6:9], np.repeat(lengths[0, :, 6:7], 3, axis=1))
    assert np.array_equal(lengths[0, :, 9:12], np.repeat(lengths[0, :, 9:10], 3, axis=1))


def test_rest_lengths_stay_in_the_actuated_range():
    cpg = make_cpg(get_robot("superball"))
    rng = np.random.default_rng(0)
    p = np.column_stack(
        [
            rng.uniform(0.1, 1.0, 64),
            rng.uniform(-np.pi, np.pi, 64),
            *rng.uniform(0.0, 0.25, (3, 64)),
        ]
    )
    state = np.stack([cpg.initial_state(rng) for _ in range(64)])
    lengths, final = cpg.run(state, p, 1000, DT)
    assert lengths.shape == (64, 1000, 12) and final.shape == (64, cpg.state_size)
    amplitude = np.concatenate(
        [np.repeat(p[:, 3:4], 6, 1), np.repeat(p[:, [2]], 3, 1), np.repeat(p[:, [4]], 3, 1)], 1
    )
    assert (lengths <= cpg.rest_length_m + 1e-9).all()
    # the amplitude state overshoots its target by well under 10 % on the way up
    assert (lengths >= cpg.rest_length_m - 2.2 * amplitude[:, None, :] - 1e-9).all()


def test_zero_amplitudes_hold_the_rest_shape():
    cpg = superball_cpg()
    lengths, _ = cpg.run(cpg.initial_state(), np.array([0.5, 1.0, 0.0, 0.0, 0.0]), 500, DT)
    assert np.array_equal(lengths[0], np.broadcast_to(cpg.rest_setpoints(), (500, 12)))


def test_a_row_does_not_depend_on_its_batch():
    cpg = superball_cpg()
    rng = np.random.default_rng(3)
    p = np.array([[0.5, 1.0, 0.1, 0.2, 0.0], [0.9, -2.0, 0.0, 0.05, 0.2]])
    state = np.stack([cpg.initial_state(rng) for _ in range(2)])
    both, final = cpg.run(state, p, 800, DT)
    alone, final0 = cpg.run(state[:1], p[:1], 800, DT)
    assert np.array_equal(both[:1], alone) and np.array_equal(final[:1], final0)
