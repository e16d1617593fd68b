"""SE(2) poses: an immutable value type plus vectorised helpers; angles are wrapped only here."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


def wrap_angle(theta):
    """Wrap radians into [-π, π); works on floats and arrays."""
    return (
        (np.asarray(theta) + np.pi) % (2.0 * np.pi) - np.pi
        if isinstance(theta, np.ndarray)
        else ((theta + math.pi) % (2.0 * math.pi) - math.pi)
    )


@dataclass(frozen=True)
class SE2:
    """A planar pose: position (m) and heading (rad, wrapped to [-π, π))."""

    x: float
    y: float
    theta: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "theta", float(wrap_angle(float(self.theta))))

    def compose(self, delta: SE2) -> SE2:
        """This pose followed by `delta` expressed in this pose's frame."""
        c, s = math.cos(self.theta), math.sin(self.theta)
        return SE2(
            self.x + c * delta.x - s * delta.y,
            self.y + s * delta.x + c * delta.y,
            self.theta + delta.theta,
        )

    def inverse(self) -> SE2:
        c, s = math.cos(self.theta), math.sin(self.theta)
        return SE2(-c * self.x - s * self.y, s * self.x - c * self.y, -self.theta)

    def relative(self, other: SE2) -> SE2:
        """`other` expressed in this pose's frame: self.compose(self.relative(other)) == other."""
        return self.inverse().compose(other)

    def distance_to(self, x: float, y: float) -> float:
        return math.hypot(x - self.x, y - self.y)

    def as_array(self) -> np.ndarray:
        return np.array([self.x, self.y, self.theta])

    @classmethod
    def from_array(cls, a) -> SE2:
        return cls(float(a[0]), float(a[1]), float(a[2]))


def relative_pose(start: np.ndarray, end: np.ndarray, wrap: bool = True) -> np.ndarray:
    """Poses `end` ``(n, 3)`` in the frames of `start` ``(n, 3)``; dθ unwrapped if wrap=False."""
    d = end[:, :2] - start[:, :2]
    c, s = np.cos(start[:, 2]), np.sin(start[:, 2])
    dtheta = end[:, 2] - start[:, 2]
    if wrap:
        dtheta = wrap_angle(dtheta)
    return np.column_stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1], dtheta])


def se2_log(delta: SE2) -> np.ndarray:
    """Constant body twist (vx, vy, ω)·1 whose unit-time flow reaches `delta` from the identity."""
    th = delta.theta
    if abs(th) < 1e-9:
        return np.array([delta.x, delta.y, th])
    a = math.sin(th) / th
    b = (1.0 - math.cos(th)) / th
    det = a * a + b * b
    vx = (a * delta.x + b * delta.y) / det
    vy = (-b * delta.x + a * delta.y) / det
    return np.array([vx, vy, th])


def se2_exp(twist: np.ndarray) -> SE2:
    """Pose reached by flowing the body twist (vx, vy, ω) for unit time from the identity."""
    vx, vy, th = (float(v) for v in twist)
    if abs(th) < 1e-9:
        return SE2(vx, vy, th)
    a = math.sin(th) / th
    b = (1.0 - math.cos(th)) / th
    return SE2(a * vx - b * vy, b * vx + a * vy, th)


def arc_points(start: SE2, delta: SE2, n: int = 8) -> np.ndarray:
    """``(n, 2)`` positions along the constant-curvature arc from `start` by `delta`: the
    flow of `se2_log(delta)` for times 0..1, in one vectorised step."""
    return arcs_points(start, delta.as_array()[None], n)[0]


def arcs_points(start: SE2, deltas: np.ndarray, n: int = 8) -> np.ndarray:
    """``(m, n, 2)``: `arc_points` from `start` of each of the motions `deltas` ``(m, 3)``
    (dx m, dy m, dθ rad), in one vectorised step."""
    twists = np.array([se2_log(SE2(*d)) for d in deltas])  # (m, 3)
    vx, vy, w = (twists[:, k : k + 1] for k in range(3))
    s = np.linspace(0.0, 1.0, n)
    th = s * w
    small = np.abs(th) < 1e-9  # as se2_exp: a straight line there
    safe = np.where(small, 1.0, th)
    a = np.where(small, 1.0, np.sin(th) / safe) * s
    b = np.where(small, 0.0, (1.0 - np.cos(th)) / safe) * s
    x = a * vx - b * vy
    y = b * vx + a * vy
    c, si = math.cos(start.theta), math.sin(start.theta)
    return np.stack([start.x + c * x - si * y, start.y + si * x + c * y], axis=-1)
