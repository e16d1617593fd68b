"""cma-mae, bop-elites (pyribs) and gp-elites (ours): asks, tells and replay on made-up outcomes.

The build loop on real MuJoCo evaluations (CLI, compare, kill -9 and resume) is covered for
these methods in tests/test_compare.py (a compare, and interrupted runs resumed into its pairs).
"""

from __future__ import annotations

import numpy as np
import pytest

from gaitplan.evaluate import GaitOutcome, Transition
from gaitplan.learn import make_method
from gaitplan.learn.cma_mae import N_EMITTERS, population_size
from gaitplan.learn.gp_elites import bin_probabilities, expected_improvement


def landscape(spec, x_unit: np.ndarray) -> GaitOutcome:
    """A smooth made-up gait landscape: yaw rate from the first two parameters, velocity peaked
    at 0.6, unstable where the third parameter is above 0.8 or the velocity is low."""
    velocity = 1.5 - float(np.sum((x_unit - 0.6) ** 2))
    yaw = 180.0 * (x_unit[0] - 0.5) + 40.0 * np.sin(6.0 * x_unit[1])
    stable = velocity > 0.3 and x_unit[2] < 0.8
    return GaitOutcome(
        params=tuple(float(v) for v in x_unit), seed=0, forward_velocity_m_s=velocity,
        yaw_rate_deg_s=yaw, yaw_rate_spread_deg_s=0.0, stable=stable,
        bin=spec.bin_of(yaw) if stable else None, diverged=False, tipped=False,
        transition=Transition.zero(1.0),
    )  # fmt: skip


def drive(optimizer, n: int, seed: int = 0, in_flight: int = 1):
    """Ask and tell `n` evaluations with `in_flight` outstanding; returns the told (params,
    outcome) pairs in tell order and the QD score (sum over bins of the best velocity)."""
    spec, told, pending, best = optimizer.spec, [], [], {}
    for i in range(n + in_flight - 1):
        if i < n:
            pending.append(optimizer.ask(i % optimizer.n_nodes, np.random.default_rng([seed, i])))
        if len(pending) == in_flight or i >= n:
            params = pending.pop(0)
            outcome = landscape(spec, optimizer.box.to_unit(params))
            optimizer.tell(params, outcome)
            told.append((params, outcome))
            if outcome.bin is not None:
                best[outcome.bin] = max(best.get(outcome.bin, 0.0), outcome.forward_velocity_m_s)
    return told, sum(best.values())


def replayed(method: str, spec, told, seed: int = 0):
    fresh = make_method(method, spec, None, seed)
    for params, outcome in told:
        fresh.tell(params, outcome)
    return fresh


@pytest.mark.slow
@pytest.mark.parametrize("method", ["cma-mae", "gp-elites"])
def test_a_replayed_run_asks_what_the_live_run_asks(snake7, method):
    """The state is a function of (seed, tells): a resumed run continues the same run."""
    live = make_method(method, snake7, None, 3)
    told, _ = drive(live, 80)
    again = replayed(method, snake7, told, 3)
    for i in range(5):
        a, b = (
            live.ask(0, np.random.default_rng([9, i])),
            again.ask(0, np.random.default_rng([9, i])),
        )
        assert np.array_equal(a, b)
    other = replayed(method, snake7, told, 4)  # another run seed: other emitters / draws
    if method == "cma-mae":
        assert not np.array_equal(
            live.ask(0, np.random.default_rng(1)), other.ask(0, np.random.default_rng(1))
        )


@pytest.mark.slow
def test_cma_mae_hands_out_whole_generations_one_solution_at_a_time(snake7):
    cma = make_method("cma-mae", snake7, None, 0)
    lam = population_size(snake7.n_params)
    assert lam == 10 and len(cma.emitters) == N_EMITTERS  # 4 + floor(3 ln 9)
    first = [g.solutions.copy() for g in cma.generations]
    asked = np.array(
        [cma.box.to_unit(cma.ask(0, np.random.default_rng(i))) for i in range(3 * lam)]
    )
    members = np.concatenate(first)
    assert all(np.abs(members - x).max(axis=1).min() < 1e-9 for x in asked)  # nothing else
    assert len({tuple(np.round(x, 12)) for x in asked}) == 3 * lam  # none twice
    # every member is out: the next ask is a mutation of an elite (uniform: archive empty)
    extra = cma.box.to_unit(cma.ask(0, np.random.default_rng(99)))
    assert np.abs(members - extra).max(axis=1).min() > 1e-6
    for x in asked[:lam]:  # emitter 0's generation... in the order handed (round robin)
        cma.tell(cma.box.from_unit(x), landscape(snake7, x))
    told_per_emitter = cma.n_told
    assert sum(told_per_emitter) == lam
    # the emitters were served round robin, so none has its whole generation back yet
    assert all(np.array_equal(g.solutions, f) for g, f in zip(cma.generations, first))
    for x in asked[lam:]:
        cma.tell(cma.box.from_unit(x), landscape(snake7, x))
    assert all(not np.array_equal(g.solutions, f) for g, f in zip(cma.generations, first))
    assert cma.archive.stats.num_elites > 0


@pytest.mark.slow
def test_cma_mae_never_makes_an_unstable_gait_an_elite(snake7):
    cma = make_method("cma-mae", snake7, None, 0)
    x = cma.generations[0].solutions[0]
    outcome = landscape(snake7, x)
    unstable = GaitOutcome(**{**outcome.__dict__, "stable": False, "bin": None})
    cma.tell(cma.box.from_unit(x), unstable)
    assert cma.archive.empty and cma.generations[0].told[0]


def test_expected_improvement_and_bin_probabilities():
    ei = expected_improvement(np.array([1.0, 0.0]), np.array([1e-12, 1.0]), np.array([0.5, 2.0]))
    assert ei.shape == (2, 2)
    assert np.isclose(ei[0, 0], 0.5) and np.isclose(ei[0, 1], 0.0)  # certain: max(μ - best, 0)
    assert 0 < ei[1, 1] < ei[1, 0]  # uncertain: positive, larger over a lower best
    p = bin_probabilities(np.array([0.0, 100.0]), np.array([1.0, 1.0]), np.array([-5.0, 5.0, 10.0]))
    assert np.isclose(p[0, 0], 1.0) and np.allclose(p[1], 0.0)  # far outside: no bin


@pytest.mark.slow
def test_gp_elites_fills_bins_faster_than_map_elites_on_a_smooth_landscape(snake7):
    """Not a benchmark (the real one is tools/experiments/compare_qd): a smoke check that the
    acquisition works on a landscape where a shared yaw-rate model is right."""
    _, ours = drive(make_method("gp-elites", snake7, None, 0), 150, in_flight=2)
    _, theirs = drive(make_method("map-elites", snake7, None, 0), 150, in_flight=2)
    assert ours > theirs


@pytest.mark.slow
def test_bop_elites_asks_its_sobol_design_then_an_ejie_maximiser(superball, monkeypatch):
    from gaitplan.learn import bop_elites

    monkeypatch.setattr(bop_elites, "SEARCH_RESTARTS", 1)  # one pattern search, not 5
    bop = make_method("bop-elites", superball, None, 0)
    assert bop.emitter._search_nrestarts == 1
    n_initial = len(bop.initial)
    assert n_initial == 10 * superball.n_params
    told, _ = drive(bop, n_initial)
    asked = np.array([bop.box.to_unit(p) for p, _ in told])
    assert np.allclose(asked, bop.initial)  # the design, in order
    assert bop.emitter.num_evals == n_initial
    x = bop.box.to_unit(bop.ask(0, np.random.default_rng(0)))  # one EJIE maximisation
    assert x.shape == (superball.n_params,) and ((0 <= x) & (x <= 1)).all()
    assert np.abs(bop.initial - x).max(axis=1).min() > 1e-9


@pytest.mark.slow
def test_cma_mae_restarts_at_x0_while_no_gait_is_an_elite(superball):
    """superball: almost no uniform gait is stable in a bin, so CMA-ES stops (flat ranking)
    before the archive has an elite; pyribs 0.12 would restart from a random elite and raise."""
    cma = make_method("cma-mae", superball, None, 0)
    for i in range(400):
        params = cma.ask(0, np.random.default_rng(i))
        o = landscape(superball, cma.box.to_unit(params))
        cma.tell(params, GaitOutcome(**{**o.__dict__, "stable": False, "bin": None}))
    assert cma.archive.empty and all(e.restarts > 0 for e in cma.emitters)


def test_gp_elites_models_its_asks_after_its_initial_design(snake7):
    """Uniform asks for the first `n_initial` tells, model-based after, stable or not."""
    from gaitplan.learn.gp_elites import GPElitesOptions

    for n_initial in (4, 8):
        optimizer = make_method("gp-elites", snake7, GPElitesOptions(n_initial=n_initial), 0)
        rng = np.random.default_rng(0)
        for _ in range(4):
            x = rng.uniform(size=optimizer.box.dim)
            optimizer.tell(optimizer.box.from_unit(x), landscape(snake7, x))
        optimizer.ask(0, np.random.default_rng(1))
        assert (optimizer.model is not None) == (n_initial == 4)


def test_shared_kernel_gp_predicts_as_scikit_learn_does_with_the_same_kernel():
    """The numpy GP is scikit-learn's GaussianProcessRegressor (normalize_y) at fixed
    hyperparameters, for every output column at once."""
    from sklearn.gaussian_process import GaussianProcessRegressor

    from gaitplan.learn.surrogates import SharedKernelGP

    rng = np.random.default_rng(0)
    X = rng.random((60, 5))
    Y = np.c_[np.sin(3 * X[:, 0]) + X[:, 1], 10 * X[:, 2] ** 2 + rng.normal(0, 0.1, 60)]
    kernel = SharedKernelGP.fit_kernel(X, Y)
    mean, std = SharedKernelGP(kernel).fit(X, Y).predict(X[:7] + 0.01)
    reference = GaussianProcessRegressor(kernel, normalize_y=True, optimizer=None).fit(X, Y)
    ref_mean, ref_std = reference.predict(X[:7] + 0.01, return_std=True)
    assert mean.shape == std.shape == (7, 2)
    np.testing.assert_allclose(mean, ref_mean, atol=1e-8)
    np.testing.assert_allclose(std, ref_std, atol=1e-8)


def test_gp_elites_learns_where_gaits_are_stable_from_unstable_gaits_alone(superball):
    """No gait told is stable, but their yaw-rate spread falls towards x0 = 1 and would pass
    the test (5 deg/s) beyond x0 = 0.9, where no gait was told: P(stable) is high there and
    nil where the spread is large, and the asks go there (the test's thresholds are modelled)."""
    optimizer = make_method("gp-elites", superball, None, 0)
    rng = np.random.default_rng(0)
    for _ in range(40):
        x = rng.uniform(size=optimizer.box.dim)
        x[0] *= 0.85
        spread = 5.0 * np.exp(3.0 * (0.9 - x[0]))  # the test's maximum at x0 = 0.9
        outcome = GaitOutcome(
            params=tuple(optimizer.box.from_unit(x)), seed=0, forward_velocity_m_s=0.3,
            yaw_rate_deg_s=0.0, yaw_rate_spread_deg_s=float(spread), stable=False, bin=None,
            diverged=False, tipped=False, transition=Transition.zero(1.0),
        )  # fmt: skip
        optimizer.tell(optimizer.box.from_unit(x), outcome)
    low, high = np.full((1, 5), 0.5), np.full((1, 5), 0.5)
    low[0, 0], high[0, 0] = 0.05, 0.98
    p_low, p_high = (optimizer.predict(p)[2] for p in (low, high))
    assert p_low[0] < 0.01 < 0.2 < p_high[0]
    asks = [optimizer.box.to_unit(optimizer.ask(0, np.random.default_rng(i))) for i in range(5)]
    assert min(a[0] for a in asks) > 0.85
