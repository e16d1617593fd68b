"""One gait's outcome as the text `gaitplan evaluate` prints."""

from __future__ import annotations

from gaitplan.evaluate.outcome import GaitOutcome
from gaitplan.robots.spec import RobotSpec


def outcome_json(spec: RobotSpec, outcome: GaitOutcome) -> dict:
    """`gaitplan evaluate --json`: the robot, the parameters evaluated (every one, by name, in
    the robot's units) and the seed, then the outcome."""
    return {
        "robot": spec.name,
        "params": dict(zip(spec.param_names, outcome.params)),
        "seed": outcome.seed,
        **outcome.to_dict(),
    }


def outcome_text(spec: RobotSpec, outcome: GaitOutcome) -> str:
    """The gait, its velocity and yaw rate, stability and expected motion per primitive."""
    named = ", ".join(f"{n}={v:.4g}" for n, v in zip(spec.param_names, outcome.params))
    t = outcome.transition
    return "\n".join(
        [
            f"{spec.name} gait: {named}",
            f"  forward velocity {outcome.forward_velocity_m_s:.3f} m/s, yaw rate "
            f"{outcome.yaw_rate_deg_s:.2f} deg/s (window spread {outcome.yaw_rate_spread_deg_s:.2f})",
            f"  stable {outcome.stable}, bin {outcome.bin}, diverged {outcome.diverged}, "
            f"tipped {outcome.tipped}",
            f"  per {t.duration_s:g} s primitive: dx {t.dx_m:.3f} m, dy {t.dy_m:.3f} m, "
            f"dtheta {t.dtheta_rad:.3f} rad",
        ]
    )
