"""Candidate generation for the nodes: uniform draws and kNN-biased rejection sampling (§4.4)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

Proposal = Callable[[np.random.Generator, int], np.ndarray]


def uniform_candidates(rng: np.random.Generator, n: int, dim: int) -> np.ndarray:
    """``(n, dim)`` points uniform in the unit cube."""
    return rng.random((n, dim))


def mixture_proposal(anchors: np.ndarray, scale: float, uniform_share: float = 0.5) -> Proposal:
    """Half uniform points, half Gaussian steps (σ = `scale`) from random `anchors` ``(m, dim)``.

    The rejection sampler accepts only what the classifier predicts positive either way; the
    local half just makes acceptance likely when the positive region is a small part of the cube.
    """
    anchors = np.asarray(anchors, dtype=float)
    dim = anchors.shape[1]

    def propose(rng: np.random.Generator, n: int) -> np.ndarray:
        n_uniform = n if len(anchors) == 0 else int(round(n * uniform_share))
        picks = anchors[rng.integers(len(anchors), size=n - n_uniform)] if len(anchors) else None
        local = (
            np.empty((0, dim))
            if picks is None
            else np.clip(picks + rng.normal(0.0, scale, picks.shape), 0.0, 1.0)
        )
        return np.concatenate([uniform_candidates(rng, n_uniform, dim), local])

    return propose


def rejection_sample(
    rng: np.random.Generator,
    classifier,
    proposal: Proposal,
    n_target: int,
    batch: int = 256,
    max_draws: int = 2048,
) -> tuple[np.ndarray, int]:
    """Candidates that `classifier` predicts positive ``(m, dim)``, and how many of them are.

    Draws batches from `proposal` until `n_target` points are predicted positive or `max_draws`
    points were tried, and returns the positives found (1 <= m <= n_target). Fallback when none
    is positive (early on, or for a bin nobody has reached yet): the `n_target` drawn points of
    highest predicted probability, which are plain proposal draws when the classifier predicts
    0 everywhere.
    """
    accepted: list[np.ndarray] = []
    n_accepted = 0
    drawn: list[np.ndarray] = []
    probas: list[np.ndarray] = []
    n_drawn = 0
    while n_accepted < n_target and n_drawn < max_draws:
        x = proposal(rng, batch)
        p = classifier.predict_proba(x)
        positive = p > 0.5
        accepted.append(x[positive])
        n_accepted += int(positive.sum())
        drawn.append(x)
        probas.append(p)
        n_drawn += batch
    if n_accepted:
        return np.concatenate(accepted)[:n_target], min(n_accepted, n_target)
    x, p = np.concatenate(drawn), np.concatenate(probas)
    return x[np.argsort(-p, kind="stable")[:n_target]], 0
