"""The CPG parameter box and its unit cube, where the GP and kNN models work."""

from __future__ import annotations

import numpy as np

from gaitplan.robots.spec import RobotSpec


class UnitBox:
    """Affine map between a robot's parameter box and [0, 1]^dim (models see only unit points)."""

    def __init__(self, lower: np.ndarray, upper: np.ndarray):
        self.lower = np.asarray(lower, dtype=float)
        self.upper = np.asarray(upper, dtype=float)
        if self.lower.shape != self.upper.shape or not (self.upper > self.lower).all():
            raise ValueError("need lower < upper, same shape")

    @classmethod
    def for_robot(cls, spec: RobotSpec) -> UnitBox:
        return cls(spec.lower_bounds, spec.upper_bounds)

    @property
    def dim(self) -> int:
        return len(self.lower)

    def to_unit(self, params: np.ndarray) -> np.ndarray:
        """Parameters ``(..., dim)`` -> unit-cube points ``(..., dim)``."""
        return (np.asarray(params, dtype=float) - self.lower) / (self.upper - self.lower)

    def from_unit(self, x: np.ndarray) -> np.ndarray:
        """Unit-cube points ``(..., dim)`` -> parameters, clipped into the box."""
        x = np.clip(np.asarray(x, dtype=float), 0.0, 1.0)
        return np.clip(self.lower + x * (self.upper - self.lower), self.lower, self.upper)
