"""Records of a gait evaluation: the measured motion and the expected SE(2) transition."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Transition:
    """Expected SE(2) motion over one primitive, in the frame of the pose it starts from.

    `cov` is the 3×3 covariance of (dx_m, dy_m, dtheta_rad) over the measured windows.
    """

    dx_m: float
    dy_m: float
    dtheta_rad: float
    duration_s: float
    cov: tuple[tuple[float, float, float], ...]

    def to_dict(self) -> dict:
        return {
            "dx_m": self.dx_m,
            "dy_m": self.dy_m,
            "dtheta_rad": self.dtheta_rad,
            "duration_s": self.duration_s,
            "cov": [list(row) for row in self.cov],
        }

    @classmethod
    def from_dict(cls, d: dict) -> Transition:
        return cls(
            float(d["dx_m"]),
            float(d["dy_m"]),
            float(d["dtheta_rad"]),
            float(d["duration_s"]),
            tuple(tuple(float(v) for v in row) for row in d["cov"]),
        )

    @classmethod
    def zero(cls, duration_s: float) -> Transition:
        return cls(0.0, 0.0, 0.0, duration_s, ((0.0,) * 3,) * 3)


@dataclass(frozen=True)
class GaitOutcome:
    """Steady-state motion of one parameter vector (thesis §4.2: the objective's inputs)."""

    params: tuple[float, ...]
    seed: int
    forward_velocity_m_s: float
    yaw_rate_deg_s: float
    yaw_rate_spread_deg_s: float
    stable: bool
    bin: int | None
    diverged: bool
    tipped: bool
    transition: Transition

    def to_dict(self) -> dict:
        return {
            "forward_velocity_m_s": self.forward_velocity_m_s,
            "yaw_rate_deg_s": self.yaw_rate_deg_s,
            "yaw_rate_spread_deg_s": self.yaw_rate_spread_deg_s,
            "stable": self.stable,
            "bin": self.bin,
            "diverged": self.diverged,
            "tipped": self.tipped,
            "transition": self.transition.to_dict(),
        }
