"""GP-Elites (ours): expected QD gain from shared velocity and yaw-rate GPs, asked around the
elites.

Designed from what the committed comparisons show (tools/experiments/compare_snake7*/,
compare_superball*/): BOkNN's per-bin GPs see only their own bin's samples, so a bin learns
nothing from its neighbours; MAP-Elites wins by mutating elites, whose children near a bin
edge land in the neighbouring bin; and on superball a run stays in the gait family of its
first in-bin gait. So, on every ask:

1. **Candidates** ``(N_CANDIDATES, dim)`` in the unit cube, drawn with the evaluation's own
   generator: Gaussian steps from the elites (one per filled bin; σ ∈ `ELITE_SIGMAS`, small
   trust regions as in TuRBO, and MAP-Elites' σ = 0.1), steps from any stable sample
   (`SAMPLE_SHARE`, σ = 0.1: other gait families keep getting proposals) and uniform points
   (`UNIFORM_SHARE`: a restart anywhere the models find promising).
2. **Models, shared by all bins**: one GP of forward velocity (m/s) and one of yaw rate
   (deg/s), both on every stable sample whatever its bin (capped: each bin's fastest plus the
   most recent), hyperparameters re-fitted when the stable set has grown by `HYPEROPT_GROWTH`;
   and the kNN fraction of stable neighbours (k = 5, Laplace-smoothed) as the probability that
   a candidate is stable at all (the feasibility filter).
3. **Acquisition**: the expected gain of the QD score, P(stable) · Σ_k P(bin k) ·
   EI(velocity over bin k's best, or over 0 for an empty bin), with P(bin k) from the yaw
   GP's normal predictive between bin k's edges — BOP-Elites' EJIE with models of stable gaits
   and a feasibility factor, maximised over elite-centred candidates instead of by a global
   pattern search, which is what keeps its ask in milliseconds.

Until `MethodOptions.gp_elites_min_stable` (6) stable samples exist it samples uniformly, like
the other methods.
Asynchronous: candidates within `PENDING_RADIUS` of a point asked and not yet told are
penalised (so two workers do not evaluate the same optimum). The models are functions of the
tells, so with one worker a resumed run asks what the uninterrupted run asked.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.special import ndtr
from sklearn.neighbors import KDTree

from gaitplan.evaluate.outcome import GaitOutcome
from gaitplan.learn.candidates import uniform_candidates
from gaitplan.learn.optimizer import MethodOptions, Optimizer
from gaitplan.learn.surrogates import GPSurrogate
from gaitplan.robots.spec import RobotSpec

N_CANDIDATES = 384
ELITE_SIGMAS = (0.03, 0.1, 0.2)  # of the unit cube
SAMPLE_SHARE = 0.2
UNIFORM_SHARE = 0.2
SAMPLE_SIGMA = 0.1
MAX_GP_POINTS = 200
MAX_HYPEROPT_POINTS = 80
HYPEROPT_GROWTH = 1.5
N_NEIGHBORS = 5
PENDING_RADIUS = 0.05
SQRT_2PI = np.sqrt(2 * np.pi)  # the normal pdf's constant, as scipy.stats.norm has it


def expected_improvement(mean: np.ndarray, std: np.ndarray, best: np.ndarray) -> np.ndarray:
    """E[max(V - best, 0)] for V ~ N(mean, std²): ``(n,)`` means/stds, ``(k,)`` bests -> ``(n, k)``."""
    std = np.maximum(std, 1e-9)[:, None]
    z = (mean[:, None] - best[None, :]) / std
    return (mean[:, None] - best[None, :]) * ndtr(z) + std * (np.exp(-(z**2) / 2.0) / SQRT_2PI)


def bin_probabilities(mean: np.ndarray, std: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """P(yaw rate in bin k) ``(n, n_bins)`` for yaw ~ N(mean, std²) (deg/s), bins between `edges`."""
    cdf = ndtr((edges[None, :] - mean[:, None]) / np.maximum(std, 1e-9)[:, None])
    return np.diff(cdf, axis=1)


class _SharedGP:
    """A GP over the stable samples; hyperparameters refitted only when the stable set reaches
    the next size min_stable·growth^j (a function of the tells alone: replay-safe)."""

    def __init__(self, min_stable: int):
        self.min_stable = min_stable
        self._kernel = None
        self._kernel_at = 0
        self.model: GPSurrogate | None = None

    def update(self, X: np.ndarray, y: np.ndarray, stable_rows: np.ndarray, keep: np.ndarray):
        size = self.min_stable
        while math.ceil(size * HYPEROPT_GROWTH) <= len(stable_rows):
            size = math.ceil(size * HYPEROPT_GROWTH)
        if size != self._kernel_at:
            rows = stable_rows[:size][-MAX_HYPEROPT_POINTS:]
            self._kernel = GPSurrogate(optimize=True).fit(X[rows], y[rows]).kernel_
            self._kernel_at = size
        self.model = GPSurrogate(self._kernel, optimize=False).fit(X[keep], y[keep])


class GPElites(Optimizer):
    name = "gp-elites"

    def __init__(self, spec: RobotSpec, options: MethodOptions | None = None, seed: int = 0):
        super().__init__(spec, options, seed)
        self.edges = np.asarray(spec.yaw_rate_bin_edges_deg_s, dtype=float)
        self._x: list[np.ndarray] = []
        self._stable: list[bool] = []
        self._velocity: list[float] = []
        self._yaw: list[float] = []
        self._bin: list[int] = []  # -1 outside the bins or unstable
        self.best = np.zeros(spec.n_bins)  # m/s; 0 = empty bin (QD score counts it as 0)
        self.elites = np.full((spec.n_bins, self.box.dim), np.nan)
        self.min_stable = max(1, self.options.gp_elites_min_stable)
        self.velocity_gp, self.yaw_gp = _SharedGP(self.min_stable), _SharedGP(self.min_stable)
        self._fitted_at = -1
        self._pending: list[np.ndarray] = []  # asked this session, not told yet

    def tell(self, params: np.ndarray, outcome: GaitOutcome) -> int:
        channel = super().tell(params, outcome)
        x = self.box.to_unit(params)
        stable = bool(outcome.stable) and math.isfinite(outcome.yaw_rate_deg_s)
        k = -1 if not stable or outcome.bin is None else int(outcome.bin)
        self._x.append(x)
        self._stable.append(stable)
        self._velocity.append(float(outcome.forward_velocity_m_s) if stable else 0.0)
        self._yaw.append(float(outcome.yaw_rate_deg_s) if stable else 0.0)
        self._bin.append(k)
        if k >= 0 and outcome.forward_velocity_m_s > self.best[k]:
            self.best[k] = outcome.forward_velocity_m_s
            self.elites[k] = x
        if self._pending:
            d = [np.abs(p - x).max() for p in self._pending]
            if min(d) < 1e-9:
                self._pending.pop(int(np.argmin(d)))
        return channel

    def _ask_unit(self, node, rng):
        n_stable = int(np.sum(self._stable))
        if n_stable < self.min_stable:
            x = uniform_candidates(rng, 1, self.box.dim)[0]
        else:
            candidates = self.candidates(rng)
            x = candidates[int(np.argmax(self.acquisition(candidates)))]
        self._pending.append(x)
        return x

    def candidates(self, rng: np.random.Generator) -> np.ndarray:
        """``(N_CANDIDATES, dim)`` unit points: elite steps, sample steps and uniform points."""
        dim = self.box.dim
        n_uniform = int(N_CANDIDATES * UNIFORM_SHARE)
        n_sample = int(N_CANDIDATES * SAMPLE_SHARE)
        n_elite = N_CANDIDATES - n_uniform - n_sample
        elites = self.elites[~np.isnan(self.elites[:, 0])]
        stable_x = np.asarray(self._x)[np.asarray(self._stable)]
        if len(elites) == 0:
            elites = stable_x
        parents = elites[rng.integers(len(elites), size=n_elite)]
        sigmas = np.asarray(ELITE_SIGMAS)[rng.integers(len(ELITE_SIGMAS), size=n_elite)]
        near_elites = parents + rng.normal(size=(n_elite, dim)) * sigmas[:, None]
        starts = stable_x[rng.integers(len(stable_x), size=n_sample)]
        near_samples = starts + rng.normal(0.0, SAMPLE_SIGMA, (n_sample, dim))
        points = np.concatenate(
            [near_elites, near_samples, uniform_candidates(rng, n_uniform, dim)]
        )
        return np.clip(points, 0.0, 1.0)

    def acquisition(self, candidates: np.ndarray) -> np.ndarray:
        """Expected QD-score gain ``(n,)`` of each candidate ``(n, dim)`` (m/s)."""
        self._refit()
        v_mean, v_std = self.velocity_gp.model.predict(candidates)
        y_mean, y_std = self.yaw_gp.model.predict(candidates)
        gain = expected_improvement(v_mean, v_std, self.best)
        p_bin = bin_probabilities(y_mean, y_std, self.edges)
        score = self.p_stable(candidates) * np.sum(p_bin * gain, axis=1)
        for p in self._pending:
            near = np.abs(candidates - p).max(axis=1) < PENDING_RADIUS
            score[near] *= 0.01
        return score

    def p_stable(self, candidates: np.ndarray) -> np.ndarray:
        """Laplace-smoothed fraction of stable samples among each candidate's k nearest ``(n,)``."""
        X = np.asarray(self._x)
        stable = np.asarray(self._stable, dtype=float)
        k = min(N_NEIGHBORS, len(X))
        nearest = KDTree(X).query(candidates, k=k, return_distance=False)
        return (stable[nearest].sum(axis=1) + 0.5) / (k + 1.0)

    def _refit(self) -> None:
        stable_rows = np.flatnonzero(self._stable)
        n = len(stable_rows)  # unstable tells leave the GPs' data as it was
        if self._fitted_at == n:
            return
        X, velocity = np.asarray(self._x), np.asarray(self._velocity)
        keep = self.training_rows(stable_rows, velocity)
        self.velocity_gp.update(X, velocity, stable_rows, keep)
        self.yaw_gp.update(X, np.asarray(self._yaw), stable_rows, keep)
        self._fitted_at = n

    def training_rows(self, stable_rows: np.ndarray, velocity: np.ndarray) -> np.ndarray:
        """At most MAX_GP_POINTS stable rows: each bin's fastest, then the most recent."""
        if len(stable_rows) <= MAX_GP_POINTS:
            return stable_rows
        bins = np.asarray(self._bin)[stable_rows]
        per_bin = MAX_GP_POINTS // (2 * self.spec.n_bins)
        keep: list[int] = []
        for k in range(self.spec.n_bins):
            rows = stable_rows[bins == k]
            keep.extend(rows[np.argsort(-velocity[rows], kind="stable")[:per_bin]])
        rest = np.setdiff1d(stable_rows, keep)
        keep.extend(rest[-(MAX_GP_POINTS - len(keep)) :])
        return np.sort(np.asarray(keep, dtype=int))
