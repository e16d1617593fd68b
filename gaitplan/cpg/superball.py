"""SUPERball CPG (thesis §3.2, Fig. 3.2): a 6-node ring chain and a 2-node side chain.

Oscillators 0..5 drive the actuated ring cables ring0..ring5 in cycle order; they form a chain
coupled in series, bidirectionally, with equal weights, locking at a phase lag `dphi` between
neighbours, all at frequency ν, target amplitude A_C. Oscillators 6 and 7 drive the left and
right triangles (three cables each, driven alike); they lock in anti-phase at 3ν with target
amplitudes A_L and A_R. The two chains are not coupled to each other (the thesis: "entirely
separate", sharing only the frequency parameter).

Oscillator output x = r (1 + cos θ) ∈ [0, 2R] m is a cable *contraction*: the setpoint of an
actuated cable (its rest length, what the pull-only position actuator tracks) is
ℓ = ℓ0 − x, with ℓ0 the rest length of every cable at rest. Zero amplitudes therefore leave the
robot in its pretensioned rest shape; A = 0.25 m shortens a 0.9 m cable to 0.4 m at the peak.
On the limit cycle ℓ_ring,k(t) = ℓ0 − A_C (1 + cos(2πνt + kΔφ + φ0)) and
ℓ_left/right(t) = ℓ0 − A_L/R (1 + cos(6πνt + φ1 (+π for right))).

Parameters (robot spec order): nu, dphi, A_L, A_C, A_R.
"""

from __future__ import annotations

import numpy as np

from gaitplan.cpg.oscillators import (
    OscillatorCPG,
    OscillatorDrive,
    OscillatorNetwork,
    oscillator_output,
)
from gaitplan.errors import InputError

N_RING = 6
N_SIDE = 2
SIDE_FREQUENCY_RATIO = 3.0
CABLES_PER_TRIANGLE = 3
PARAM_NAMES = ("nu", "dphi", "A_L", "A_C", "A_R")


def _coupling_matrix() -> np.ndarray:
    n = N_RING + N_SIDE
    c = np.zeros((n, n))
    for k in range(N_RING - 1):
        c[k, k + 1] = c[k + 1, k] = 1.0
    c[N_RING, N_RING + 1] = c[N_RING + 1, N_RING] = 1.0
    return c


class SuperballCPG(OscillatorCPG):
    """Maps Θ = (ν, Δφ, A_L, A_C, A_R) to the 12 actuated cables' rest lengths (m).

    Outputs, in order: ring0..ring5, left0..left2, right0..right2 (the spec's actuators).
    """

    n_outputs = N_RING + 2 * CABLES_PER_TRIANGLE
    param_names = PARAM_NAMES

    def __init__(self, rest_length_m: float) -> None:
        """`rest_length_m`: every actuated cable's rest length ℓ0 (m), the setpoint at rest."""
        self.rest_length_m = rest_length_m
        self.network = OscillatorNetwork(_coupling_matrix())

    @classmethod
    def for_robot(cls, spec) -> SuperballCPG:
        """The CPG of kind ``superball-ring-and-sides`` for `spec`, ℓ0 read from its model: the
        top of the actuated cables' control range (a cable only ever contracts from rest)."""
        model = spec.load_model()
        tops = {float(model.actuator(name).ctrlrange[1]) for name in spec.actuators}
        if len(tops) != 1:
            raise InputError(
                f"{spec.definition_file or spec.name}: cpg.kind superball-ring-and-sides needs "
                f"one rest length, the top of every actuator's ctrlrange; got {sorted(tops)}"
            )
        return cls(tops.pop())

    def rest_setpoints(self) -> np.ndarray:
        """Setpoints ``(12,)`` m that hold the robot in its rest shape (every cable at ℓ0)."""
        return np.full(self.n_outputs, self.rest_length_m)

    def initial_state(self, rng: np.random.Generator | None = None) -> np.ndarray:
        """Zero amplitudes; ring phases 0, side phases 0 and π.

        With an rng, each chain starts at a uniform random point of its cycle (which cable
        contracts first) plus N(0, 0.1) rad per oscillator: a different, equally valid start.
        """
        n = self.network.n_oscillators
        state = np.zeros(3 * n)
        state[N_RING + 1] = np.pi
        if rng is not None:
            state[:N_RING] += rng.uniform(0.0, 2.0 * np.pi)
            state[N_RING:n] += rng.uniform(0.0, 2.0 * np.pi)
            state[:n] += rng.normal(0.0, 0.1, n)
        return state

    def drive(self, params: np.ndarray) -> OscillatorDrive:
        params = np.atleast_2d(params)
        nu, dphi, a_l, a_c, a_r = params.T
        batch = params.shape[0]
        n = N_RING + N_SIDE
        amplitude = np.concatenate(
            [np.repeat(a_c[:, None], N_RING, axis=1), a_l[:, None], a_r[:, None]], axis=1
        )
        bias = np.zeros((batch, n, n))
        for k in range(N_RING - 1):
            bias[:, k, k + 1] = dphi
            bias[:, k + 1, k] = -dphi
        bias[:, N_RING, N_RING + 1] = np.pi
        bias[:, N_RING + 1, N_RING] = -np.pi
        frequency = np.concatenate(
            [
                np.repeat(nu[:, None], N_RING, axis=1),
                np.repeat(SIDE_FREQUENCY_RATIO * nu[:, None], N_SIDE, axis=1),
            ],
            axis=1,
        )
        return OscillatorDrive(frequency, amplitude, bias)

    def setpoints(self, theta: np.ndarray, r: np.ndarray, params: np.ndarray) -> np.ndarray:
        """Rest lengths ``(B, n_steps, 12)`` m."""
        x = oscillator_output(theta, r)
        contraction = np.concatenate(
            [
                x[:, :, :N_RING],
                np.repeat(x[:, :, N_RING : N_RING + 1], CABLES_PER_TRIANGLE, axis=2),
                np.repeat(x[:, :, N_RING + 1 :], CABLES_PER_TRIANGLE, axis=2),
            ],
            axis=2,
        )
        return self.rest_length_m - contraction
