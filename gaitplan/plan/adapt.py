"""Online correction of a library's expectations from what the robot did (damage, wear, ground).

After every executed primitive the closed-loop executor knows the SE(2) motion it observed
(from the observed pose before to the one after, in the frame of the first) and the motion it
expected: the nominal model's simulation of that primitive from where it started (`replan`,
which simulates every gait it runs), or the library's (the pair expectation, or the first
primitive from rest: the policy). The residual (dx m, dy m, dθ rad) updates a model of how each
gait really moves against that expectation, whose prior mean is no difference (residual 0);
decisions use the corrected expectations (simulated or the library's, plus the correction) at
once.

- ``per-gait``: an independent conjugate Gaussian per gait and component (prior σ
  `PRIOR_SIGMA`, observation σ `NOISE_SIGMA`): a gait learns only from its own primitives.
- ``gp``: one Gaussian process over the gaits' CPG parameters (in the unit box of the robot's
  bounds; RBF kernel of length `GP_LENGTH`), as in reset-free trial-and-error (Chatzilygeroudis
  et al., 2018): a primitive of one gait also corrects its neighbours in parameter space.
- ``gp+archive``: the GP, choosing among the library's gaits and, from the builder's archive
  kept beside the library, more gaits of each bin (`gaitplan.plan.controls.with_archive_gaits`):
  after damage the best gait for a turn may be one the builder discarded.
- ``sysid``: no correction of the motions; instead `replan` identifies the physics the robot
  runs in (floor friction, gravity) from its primitives and simulates its checks there
  (`gaitplan.plan.identify`). `replan` only: the policy runs no physics.
- ``none``: the library as it is.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from gaitplan.errors import InputError
from gaitplan.geometry import SE2, wrap_angle

PRIOR_SIGMA = np.array([0.3, 0.3, 0.3])  # m, m, rad: how far a gait may be from the library
NOISE_SIGMA = np.array([0.05, 0.05, 0.05])  # m, m, rad: one primitive's scatter about its mean
GP_LENGTH = 0.3  # in the unit box of CPG parameters


def residual(expected: SE2, observed: SE2) -> np.ndarray:
    """(dx m, dy m, dθ rad) of `observed` minus `expected` (both in the primitive's start frame)."""
    return np.array(
        [
            observed.x - expected.x,
            observed.y - expected.y,
            wrap_angle(observed.theta - expected.theta),
        ]
    )


def corrected(expected: SE2, correction: np.ndarray) -> SE2:
    return SE2(
        expected.x + correction[0], expected.y + correction[1], expected.theta + correction[2]
    )


class NoCorrection:
    name = "none"

    def observe(self, control: int, residual_: np.ndarray) -> None:
        return None

    def correction(self, control: int) -> np.ndarray:
        return np.zeros(3)


@dataclass
class PerGaitCorrection:
    """Posterior mean of each gait's residual: Σr / (n + σn²/σ0²) per component."""

    n_controls: int
    name: str = "per-gait"
    sums: np.ndarray = field(init=False)
    counts: np.ndarray = field(init=False)

    def __post_init__(self) -> None:
        self.sums = np.zeros((self.n_controls, 3))
        self.counts = np.zeros(self.n_controls)

    def observe(self, control: int, residual_: np.ndarray) -> None:
        self.sums[control] += residual_
        self.counts[control] += 1

    def correction(self, control: int) -> np.ndarray:
        ratio = (NOISE_SIGMA / PRIOR_SIGMA) ** 2
        return self.sums[control] / (self.counts[control] + ratio)


@dataclass
class GPCorrection:
    """A zero-mean GP per component over the gaits' unit CPG parameters ``(n_controls, d)``."""

    unit_params: np.ndarray
    name: str = "gp"
    seen: list[int] = field(default_factory=list)
    residuals: list[np.ndarray] = field(default_factory=list)
    _cache: np.ndarray | None = None

    def _kernel(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        d2 = ((a[:, None, :] - b[None, :, :]) ** 2).sum(-1)
        return np.exp(-0.5 * d2 / GP_LENGTH**2)

    def observe(self, control: int, residual_: np.ndarray) -> None:
        self.seen.append(control)
        self.residuals.append(residual_)
        self._cache = None

    def correction(self, control: int) -> np.ndarray:
        if not self.seen:
            return np.zeros(3)
        if self._cache is None:
            x = self.unit_params[self.seen]
            k = self._kernel(x, x)[None] * PRIOR_SIGMA[:, None, None] ** 2
            k += np.eye(len(x))[None] * NOISE_SIGMA[:, None, None] ** 2
            r = np.array(self.residuals).T  # (3, n)
            alpha = np.linalg.solve(k, r[..., None])[..., 0]  # (3, n)
            k_star = self._kernel(self.unit_params, x)  # (n_controls, n)
            self._cache = (k_star @ alpha.T) * PRIOR_SIGMA**2  # (n_controls, 3)
        return self._cache[control]


def make_correction(name: str, unit_params: np.ndarray):
    """A fresh correction model by name for gaits with unit CPG parameters ``(n, d)``."""
    makers: dict[str, Callable] = {
        "none": lambda: NoCorrection(),
        "per-gait": lambda: PerGaitCorrection(len(unit_params)),
        "gp": lambda: GPCorrection(np.asarray(unit_params, dtype=float)),
        "gp+archive": lambda: GPCorrection(np.asarray(unit_params, dtype=float)),
        "sysid": lambda: NoCorrection(),
    }
    if name not in makers:
        raise InputError(
            f"adapt {name!r} is unknown; expected one of {', '.join(ADAPTATIONS)}", "adapt"
        )
    return makers[name]()


ADAPTATIONS = ("none", "per-gait", "gp", "gp+archive", "sysid")
ARCHIVE_ADAPTATIONS = ("gp+archive",)  # those that add gaits from the builder's archive
IDENTIFYING_ADAPTATIONS = ("sysid",)  # those that identify the physics, not correct motions


def corrects_motions(name: str) -> bool:
    """Whether adaptation `name` corrects the gaits' expected motions."""
    return name != "none" and name not in IDENTIFYING_ADAPTATIONS


def prediction_error_m(predicted: SE2, observed: SE2) -> float:
    return math.hypot(predicted.x - observed.x, predicted.y - observed.y)


@dataclass
class Predictor:
    """The motion (SE(2) in the start frame) a gait is expected to make next: the library's
    pair expectation after the gait running now, or from rest its first primitive (the
    library's from-rest row, or as the sweeps simulated it), plus the adaptation model's
    correction."""

    controls: object  # ControlSet
    from_rest: list[SE2]  # per control
    model: object = field(default_factory=NoCorrection)

    def base(self, control: int, previous: int | None) -> SE2:
        if previous is None:  # the library's from-rest row (schema 3), else the sweep's
            if self.controls.from_rest is not None:
                return self.controls.expected_delta(self.controls.controls[control], None)
            return self.from_rest[control]
        return self.controls.expected_delta(self.controls.controls[control], previous)

    def motion(self, control: int, previous: int | None) -> SE2:
        return corrected(self.base(control, previous), self.model.correction(control))

    def learn(
        self, control: int, previous: int | None, observed: SE2, simulated: SE2 | None = None
    ) -> float:
        """Update the model with one executed primitive's observed motion; returns the error
        (m) of the corrected prediction made before this update. `simulated`: the motion the
        executor simulated for this primitive in the nominal model from where it started
        (then the residual is the model's error there, not the library's steady-state one)."""
        base = self.base(control, previous) if simulated is None else simulated
        error = prediction_error_m(corrected(base, self.model.correction(control)), observed)
        self.model.observe(control, residual(base, observed))
        return error
