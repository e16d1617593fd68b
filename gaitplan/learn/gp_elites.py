"""GP-Elites (ours): expected QD gain from GPs over every evaluated gait, stable or not,
asked around the elites.

Designed from what the committed comparisons show (tools/experiments/compare_snake7*/,
compare_superball*/, compare_qd/): BOkNN's per-bin GPs see only their own bin's samples, so a
bin learns nothing from its neighbours; MAP-Elites wins by mutating elites, whose children near
a bin edge land in the neighbouring bin; on superball, where 0.8 % of the box is stable, every
method samples uniformly until its first stable gaits and a run stays in the gait family of
its first in-bin gait. So:

1. **Candidates** ``(N_CANDIDATES, dim)`` in the unit cube, drawn with the evaluation's own
   generator: Gaussian steps from the elites (one per filled bin; σ ∈ `ELITE_SIGMAS`, small
   trust regions as in TuRBO, and MAP-Elites' σ = 0.1), steps from any stable sample
   (`SAMPLE_SHARE`, σ = 0.1: other gait families keep getting proposals; both, before the
   first in-bin gait, from the `N_NEAR_FEASIBLE` gaits nearest to stable and in a bin) and
   uniform points (`UNIFORM_SHARE`: a restart anywhere the models find promising).
2. **One model of everything measured**: a GP with one kernel (`SharedKernelGP`) of forward
   velocity (m/s), yaw rate (deg/s) and log yaw-rate spread, trained on every gait that did not
   diverge — an unstable gait still has a measured speed, turn and spread, and the stability
   test is thresholds on exactly these (capped: each bin's fastest plus the most recent).
   P(stable) = P(velocity >= the test's minimum) · P(spread <= its maximum) from the GP's
   normal predictives (constrained BO with GP constraints, Gardner et al. 2014): unlike a kNN
   vote it can say "almost surely unstable", and it points at the stable region from the
   first dozen uniform samples, when no gait is stable yet. A tipped or diverged gait is told
   as spread `VIOLATION_LOG_SPREAD` above the maximum (a diverged one also as velocity 0).
   Hyperparameters are re-fitted when the data has grown by `HYPEROPT_GROWTH`.
3. **Acquisition**: the expected gain of the QD score, P(stable) · Σ_k P(bin k) ·
   EI(velocity over bin k's best, or over 0 for an empty bin), with P(bin k) from the yaw
   prediction between bin k's edges (in a 2-D behaviour space, cell k = bin i × speed band j
   gains E[(V − best)⁺ · 1(V in band j)], `band_gain`) — BOP-Elites' EJIE with a constraint
   model, maximised
   over elite-centred candidates instead of by a global pattern search, which keeps an ask in
   milliseconds. Because the velocity model has seen unstable gaits too, a region of fast but
   unstable gaits (superball's fast family) keeps a large expected gain wherever its
   P(stable) is not negligible.
4. **Family search, every `GPElitesOptions.explore_every`-th ask** (3; 0 = never):
   the greedy gain above does not value what a first gait of a faster family opens (every
   bin's elite can then move to it), and on superball it keeps ~95 % of its asks inside the
   first family found. So one ask in three scores P(stable) · P(in a bin) · EI(velocity over
   the fastest elite of any bin) over uniform points and steps from the fastest nearly
   steady gaits told, stable or not (a faster family shows first as fast unstable gaits) — a
   portfolio of the two goals.

The first `GPElitesOptions.n_initial` asks are uniform (the GP's initial design).
Asynchronous: candidates within `PENDING_RADIUS` of a point asked and not yet told are
penalised (so two workers do not evaluate the same optimum). The models are functions of the
tells, so with one worker a resumed run asks what the uninterrupted run asked.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.special import ndtr

from gaitplan.evaluate.outcome import GaitOutcome
from gaitplan.learn.candidates import uniform_candidates
from gaitplan.learn.optimizer import MethodOptions, Optimizer
from gaitplan.learn.surrogates import SharedKernelGP
from gaitplan.robots.spec import RobotSpec

N_CANDIDATES = 384
ELITE_SIGMAS = (0.03, 0.1, 0.2)  # of the unit cube
SAMPLE_SHARE = 0.2
UNIFORM_SHARE = 0.2
SAMPLE_SIGMA = 0.1
MAX_GP_POINTS = 300
MAX_HYPEROPT_POINTS = 100
HYPEROPT_GROWTH = 1.5
N_NEAR_FEASIBLE = 10
N_FASTEST = 20
VIOLATION_LOG_SPREAD = 3.0  # a tipped/diverged gait: spread e³ ≈ 20 times the test's maximum
MIN_SPREAD_DEG_S = 0.01  # floor before the log
PENDING_RADIUS = 0.05
SQRT_2PI = np.sqrt(2 * np.pi)  # the normal pdf's constant, as scipy.stats.norm has it


@dataclass(frozen=True)
class GPElitesOptions(MethodOptions):
    n_initial: int = 10  # uniform asks before its model (initial design; at least 2)
    explore_every: int = 3  # every k-th ask seeks a faster family (0: never)
    stored_as = {"gp_elites_n_initial": "n_initial", "gp_elites_explore_every": "explore_every"}


def expected_improvement(mean: np.ndarray, std: np.ndarray, best: np.ndarray) -> np.ndarray:
    """E[max(V - best, 0)] for V ~ N(mean, std²): ``(n,)`` means/stds, ``(k,)`` bests -> ``(n, k)``."""
    std = np.maximum(std, 1e-9)[:, None]
    z = (mean[:, None] - best[None, :]) / std
    return (mean[:, None] - best[None, :]) * ndtr(z) + std * (np.exp(-(z**2) / 2.0) / SQRT_2PI)


def bin_probabilities(mean: np.ndarray, std: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """P(yaw rate in bin k) ``(n, n_bins)`` for yaw ~ N(mean, std²) (deg/s), bins between `edges`."""
    cdf = ndtr((edges[None, :] - mean[:, None]) / np.maximum(std, 1e-9)[:, None])
    return np.diff(cdf, axis=1)


def band_gain(
    mean: np.ndarray, std: np.ndarray, best: np.ndarray, low: np.ndarray, high: np.ndarray
) -> np.ndarray:
    """E[(V − best_k)⁺ · 1(low_k ≤ V < high_k)] ``(n, k)`` for V ~ N(mean, std²): the QD gain of
    a speed-band cell k of a 2-D behaviour space, whose gaits' speeds lie in its band."""
    floor = np.maximum(best, low)  # (k,)
    p_above_high = 1.0 - ndtr((high[None, :] - mean[:, None]) / np.maximum(std, 1e-9)[:, None])
    p_in = ndtr((high[None, :] - mean[:, None]) / np.maximum(std, 1e-9)[:, None]) - ndtr(
        (floor[None, :] - mean[:, None]) / np.maximum(std, 1e-9)[:, None]
    )
    within = (
        expected_improvement(mean, std, floor)
        - expected_improvement(mean, std, high)
        - (high - floor)[None, :] * p_above_high
    )
    return np.maximum(within + (floor - best)[None, :] * np.maximum(p_in, 0.0), 0.0)


class GPElites(Optimizer):
    name = "gp-elites"
    summary = "ours: one GP of every measure, expected QD gain around the elites"
    Options = GPElitesOptions

    def __init__(self, spec: RobotSpec, options: MethodOptions | None = None, seed: int = 0):
        super().__init__(spec, options, seed)
        self.edges = np.asarray(spec.yaw_rate_bin_edges_deg_s, dtype=float)
        # a 2-D behaviour space: each cell's speed band (m/s) and its yaw-rate bin
        self.n_speed = spec.n_speed_bins
        bands = [spec.bin_ranges(k)[1] for k in range(spec.n_bins)]
        self.band_low = np.array([-np.inf if b is None else b[0] for b in bands])
        self.band_high = np.array([np.inf if b is None else b[1] for b in bands])
        self.min_velocity = spec.stability.min_forward_velocity_m_s
        self.max_log_spread = math.log(spec.stability.max_yaw_rate_deviation_deg_s)
        # One row per tell (arrays, not lists: every ask reads all of them).
        self._x = np.empty((0, self.box.dim))  # unit-cube points
        self._measured = np.empty((0, 3))  # velocity m/s, yaw rate deg/s, log spread
        self._stable = np.empty(0, dtype=bool)
        self._bin = np.empty(0, dtype=int)  # -1 outside the bins or unstable
        self.best = np.zeros(spec.n_bins)  # m/s; 0 = empty bin (QD score counts it as 0)
        self.elites = np.full((spec.n_bins, self.box.dim), np.nan)
        self.n_initial = max(2, self.options.n_initial)
        self.explore_every = max(0, self.options.explore_every)
        self.model: SharedKernelGP | None = None
        self._kernel = None  # the GP's hyperparameters, fitted at `_kernel_at` tells
        self._kernel_at = 0
        self._fitted_at = -1
        self._pending: list[np.ndarray] = []  # asked this session, not told yet

    def tell(self, params: np.ndarray, outcome: GaitOutcome) -> int:
        channel = super().tell(params, outcome)
        x = self.box.to_unit(params)
        finite = all(
            math.isfinite(v)
            for v in (
                outcome.forward_velocity_m_s,
                outcome.yaw_rate_deg_s,
                outcome.yaw_rate_spread_deg_s,
            )
        )
        stable = bool(outcome.stable) and finite
        k = -1 if not stable or outcome.bin is None else int(outcome.bin)
        self._x = np.vstack([self._x, x])
        self._measured = np.vstack([self._measured, self.measured(outcome, finite)])
        self._stable = np.append(self._stable, stable)
        self._bin = np.append(self._bin, k)
        if k >= 0 and outcome.forward_velocity_m_s > self.best[k]:
            self.best[k] = outcome.forward_velocity_m_s
            self.elites[k] = x
        if self._pending:
            d = [np.abs(p - x).max() for p in self._pending]
            if min(d) < 1e-9:
                self._pending.pop(int(np.argmin(d)))
        return channel

    def measured(self, outcome: GaitOutcome, finite: bool) -> tuple[float, float, float]:
        """What the model learns from one outcome: velocity (m/s), yaw rate (deg/s), log spread."""
        violated = self.max_log_spread + VIOLATION_LOG_SPREAD
        if outcome.diverged or not finite:
            return 0.0, 0.0, violated
        log_spread = math.log(max(outcome.yaw_rate_spread_deg_s, MIN_SPREAD_DEG_S))
        return (
            float(outcome.forward_velocity_m_s),
            float(outcome.yaw_rate_deg_s),
            max(log_spread, violated) if outcome.tipped else log_spread,
        )

    def _ask_unit(self, node, rng):
        n = len(self._x)
        if n < self.n_initial:
            x = uniform_candidates(rng, 1, self.box.dim)[0]
        elif self.explore_every and n % self.explore_every == self.explore_every - 1:
            candidates = self.explore_candidates(rng)
            x = candidates[int(np.argmax(self.explore_acquisition(candidates)))]
        else:
            candidates = self.candidates(rng)
            x = candidates[int(np.argmax(self.acquisition(candidates)))]
        self._pending.append(x)
        return x

    def explore_candidates(self, rng: np.random.Generator) -> np.ndarray:
        """``(N_CANDIDATES, dim)``: half uniform, half steps from the `N_FASTEST` told gaits,
        stable or not, of highest velocity × min(1, maximum spread / spread) (a faster gait
        family shows first as fast gaits that are nearly steady)."""
        dim = self.box.dim
        n_step = N_CANDIDATES // 2
        steady = np.exp(-self.spread_excess())
        fastest = np.argsort(-self._measured[:, 0] * steady, kind="stable")[:N_FASTEST]
        starts = self._x[fastest[rng.integers(len(fastest), size=n_step)]]
        steps = starts + rng.normal(0.0, SAMPLE_SIGMA, (n_step, dim))
        points = np.concatenate([steps, uniform_candidates(rng, N_CANDIDATES - n_step, dim)])
        return np.clip(points, 0.0, 1.0)

    def explore_acquisition(self, candidates: np.ndarray) -> np.ndarray:
        """P(stable) · P(in a bin) · EI(velocity over the fastest elite) ``(n,)``: a gait
        faster than every bin's best, in whichever bin."""
        mean, std, p_stable = self.predict(candidates)
        gain = expected_improvement(mean[:, 0], std[:, 0], self.best.max(keepdims=True))[:, 0]
        p_in_bins = bin_probabilities(mean[:, 1], std[:, 1], self.edges).sum(axis=1)
        score = p_stable * p_in_bins * gain
        return self.penalise_pending(candidates, score)

    def candidates(self, rng: np.random.Generator) -> np.ndarray:
        """``(N_CANDIDATES, dim)`` unit points: elite steps, sample steps and uniform points."""
        dim = self.box.dim
        n_uniform = int(N_CANDIDATES * UNIFORM_SHARE)
        n_sample = int(N_CANDIDATES * SAMPLE_SHARE)
        n_elite = N_CANDIDATES - n_uniform - n_sample
        elites = self.elites[~np.isnan(self.elites[:, 0])]
        stable_x = self._x[self._stable]
        if len(elites) == 0:  # no gait in a bin yet: climb from those that nearly are
            elites = stable_x = self._x[self.nearest_to_a_bin(N_NEAR_FEASIBLE)]
        parents = elites[rng.integers(len(elites), size=n_elite)]
        sigmas = np.asarray(ELITE_SIGMAS)[rng.integers(len(ELITE_SIGMAS), size=n_elite)]
        near_elites = parents + rng.normal(size=(n_elite, dim)) * sigmas[:, None]
        starts = stable_x[rng.integers(len(stable_x), size=n_sample)]
        near_samples = starts + rng.normal(0.0, SAMPLE_SIGMA, (n_sample, dim))
        points = np.concatenate(
            [near_elites, near_samples, uniform_candidates(rng, n_uniform, dim)]
        )
        return np.clip(points, 0.0, 1.0)

    def nearest_to_a_bin(self, n: int) -> np.ndarray:
        """Rows of the `n` told gaits that miss "stable and in a bin" by least: log spread and
        log velocity beyond the stability test's limits, plus the yaw rate's distance outside
        the bins in units of their whole range."""
        velocity, yaw, _ = self._measured.T
        low, high = self.edges[0], self.edges[-1]
        miss = (
            self.spread_excess()
            + np.maximum(np.log(self.min_velocity / np.maximum(velocity, 1e-6)), 0.0)
            + np.maximum(np.maximum(low - yaw, yaw - high), 0.0) / (high - low)
        )
        return np.argsort(miss, kind="stable")[:n]

    def acquisition(self, candidates: np.ndarray) -> np.ndarray:
        """Expected QD-score gain ``(n,)`` of each candidate ``(n, dim)`` (m/s)."""
        mean, std, p_stable = self.predict(candidates)
        p_bin = bin_probabilities(mean[:, 1], std[:, 1], self.edges)
        if self.n_speed == 1:
            gain = expected_improvement(mean[:, 0], std[:, 0], self.best)
        else:  # cell i·M + j: yaw-rate bin i, speed band j
            gain = band_gain(mean[:, 0], std[:, 0], self.best, self.band_low, self.band_high)
            p_bin = np.repeat(p_bin, self.n_speed, axis=1)
        score = p_stable * np.sum(p_bin * gain, axis=1)
        return self.penalise_pending(candidates, score)

    def predict(self, candidates: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The model's means and stds ``(n, 3)`` (velocity, yaw rate, log spread) at the
        candidates, refitted to the tells first, and their P(stable) ``(n,)``."""
        self._refit()
        mean, std = self.model.predict(candidates)
        return mean, std, self.p_stable(mean, std)

    def spread_excess(self) -> np.ndarray:
        """How far each told gait's log spread is above the stability test's maximum ``(n,)``
        (0 within it)."""
        return np.maximum(self._measured[:, 2] - self.max_log_spread, 0.0)

    def penalise_pending(self, candidates: np.ndarray, score: np.ndarray) -> np.ndarray:
        """`score` ``(n,)`` × 0.01 within `PENDING_RADIUS` of a point asked and not yet told."""
        for p in self._pending:
            score[np.abs(candidates - p).max(axis=1) < PENDING_RADIUS] *= 0.01
        return score

    def p_stable(self, mean: np.ndarray, std: np.ndarray) -> np.ndarray:
        """P(velocity >= minimum) · P(log spread <= log maximum) ``(n,)`` from the predictives."""
        fast_enough = ndtr((mean[:, 0] - self.min_velocity) / np.maximum(std[:, 0], 1e-9))
        steady = ndtr((self.max_log_spread - mean[:, 2]) / np.maximum(std[:, 2], 1e-9))
        return fast_enough * steady

    def _refit(self) -> None:
        n = len(self._x)
        if self._fitted_at == n:
            return
        X, Y = self._x, self._measured
        size = self.n_initial  # hyperparameters at sizes n_initial·growth^j: replay-safe
        while math.ceil(size * HYPEROPT_GROWTH) <= n:
            size = math.ceil(size * HYPEROPT_GROWTH)
        if size != self._kernel_at:
            rows = np.arange(size)[-MAX_HYPEROPT_POINTS:]
            self._kernel = SharedKernelGP.fit_kernel(X[rows], Y[rows])
            self._kernel_at = size
        keep = self.training_rows(Y[:, 0])
        self.model = SharedKernelGP(self._kernel).fit(X[keep], Y[keep])
        self._fitted_at = n

    def training_rows(self, velocity: np.ndarray) -> np.ndarray:
        """At most MAX_GP_POINTS rows: each bin's fastest, then the most recent."""
        n = len(velocity)
        if n <= MAX_GP_POINTS:
            return np.arange(n)
        bins = self._bin
        per_bin = MAX_GP_POINTS // (2 * self.spec.n_bins)
        keep: list[int] = []
        for k in range(self.spec.n_bins):
            rows = np.flatnonzero(bins == k)
            keep.extend(rows[np.argsort(-velocity[rows], kind="stable")[:per_bin]])
        rest = np.setdiff1d(np.arange(n), keep)
        keep.extend(rest[-(MAX_GP_POINTS - len(keep)) :])
        return np.sort(np.asarray(keep, dtype=int))


DECLARED_METHODS = (GPElites,)
