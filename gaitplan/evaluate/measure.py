"""Turn a measured trace into steady-state velocity, yaw rate and the expected SE(2) transition."""

from __future__ import annotations

import numpy as np

from gaitplan.evaluate.outcome import Transition
from gaitplan.geometry import relative_pose


def forward_velocity_m_s(xy: np.ndarray, heading: np.ndarray, dt_s: float) -> float:
    """Mean velocity of the reference point along the heading. xy ``(n, 2)``, heading ``(n,)``."""
    step = np.diff(xy, axis=0)
    mid = 0.5 * (heading[1:] + heading[:-1])
    along = step[:, 0] * np.cos(mid) + step[:, 1] * np.sin(mid)
    return float(along.sum() / (dt_s * len(step)))


def yaw_rate_deg_s(heading: np.ndarray, dt_s: float) -> float:
    """Least-squares slope of the unwrapped heading, deg/s; robust to the gait's oscillation."""
    t = np.arange(len(heading)) * dt_s
    slope = np.polyfit(t, heading, 1)[0]
    return float(np.degrees(slope))


def window_yaw_rates_deg_s(heading: np.ndarray, dt_s: float, n_windows: int) -> np.ndarray:
    """Yaw rate in each of `n_windows` equal consecutive windows."""
    chunks = np.array_split(heading, n_windows)
    return np.array([yaw_rate_deg_s(c, dt_s) for c in chunks])


def window_relative_poses(
    xy: np.ndarray, heading: np.ndarray, dt_s: float, duration_s: float, stride_s: float = 0.25
) -> np.ndarray:
    """Relative pose ``(n_windows, 3)`` over every window of `duration_s` (stride 0.25 s)."""
    span = int(round(duration_s / dt_s))
    stride = max(1, int(round(stride_s / dt_s)))
    starts = np.arange(0, len(heading) - span, stride)
    start_pose = np.column_stack([xy[starts], heading[starts]])
    end_pose = np.column_stack([xy[starts + span], heading[starts + span]])
    return relative_pose(start_pose, end_pose, wrap=False)


def transition_from_windows(rel: np.ndarray, duration_s: float) -> Transition:
    """Mean and covariance of window relative poses ``(n, 3)``; zero with fewer than 2."""
    if len(rel) < 2:
        return Transition.zero(duration_s)
    mean = rel.mean(axis=0)
    cov = np.cov(rel, rowvar=False)
    return Transition(
        float(mean[0]),
        float(mean[1]),
        float(mean[2]),
        float(duration_s),
        tuple(tuple(float(v) for v in row) for row in cov),
    )
