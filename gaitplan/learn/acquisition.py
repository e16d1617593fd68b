"""Acquisition functions: plain functions of (candidates, model) -> scores, higher is better."""

from __future__ import annotations

import numpy as np


def upper_confidence_bound(candidates: np.ndarray, model, kappa: float = 1.0) -> np.ndarray:
    """GP-UCB, the thesis' f_acq = mean + kappa·σ (kappa = 1 in §4.2); scores ``(n,)``."""
    mean, std = model.predict(candidates)
    return mean + kappa * std
