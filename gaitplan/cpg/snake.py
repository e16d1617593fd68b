"""Double-chain CPG of the snake (Ijspeert & Crespi 2007; thesis §3.1, Fig. 3.1).

Two chains of six oscillators, left (0..5) and right (6..11), one pair per joint j1..j6 (head to
tail). Joint setpoint φ_k = x_L,k − x_R,k + bias. With the defaults of the four extra parameters
the limit cycle is the thesis' φ_k∞(t) = α_k (A_L − A_R + (A_L + A_R) cos(2πνt + kΔφ + φ0)).

Parameters (robot spec order): nu, dphi, A_L, A_R, alpha, dphi_grad, bias, lr_phase, head_gain.
- alpha: amplitude gradient, α_k = 1 + alpha·(2k/5 − 1) (head 1 − alpha, tail 1 + alpha),
  times head_gain on the head joint.
- dphi_grad: the phase lag between joints k and k+1 is dphi + dphi_grad·(k − 2)/2.
- lr_phase: the left/right chains lock at π + lr_phase instead of anti-phase.
- bias: constant offset added to every joint setpoint.
"""

from __future__ import annotations

import numpy as np

from gaitplan.cpg.oscillators import (
    OscillatorCPG,
    OscillatorDrive,
    OscillatorNetwork,
    oscillator_output,
)

N_JOINTS = 6
PARAM_NAMES = ("nu", "dphi", "A_L", "A_R", "alpha", "dphi_grad", "bias", "lr_phase", "head_gain")


def _coupling_matrix() -> np.ndarray:
    c = np.zeros((2 * N_JOINTS, 2 * N_JOINTS))
    for side in (0, N_JOINTS):
        for k in range(N_JOINTS - 1):
            c[side + k, side + k + 1] = c[side + k + 1, side + k] = 1.0
    for k in range(N_JOINTS):
        c[k, N_JOINTS + k] = c[N_JOINTS + k, k] = 1.0
    return c


class SnakeCPG(OscillatorCPG):
    """Maps 9-D snake parameters to joint setpoints (rad) through the double-chain network."""

    n_outputs = N_JOINTS
    param_names = PARAM_NAMES

    def __init__(self) -> None:
        self.network = OscillatorNetwork(_coupling_matrix())

    @classmethod
    def for_robot(cls, spec) -> SnakeCPG:
        """The CPG of kind ``snake-double-chain`` (it needs nothing of the robot's spec)."""
        return cls()

    def rest_setpoints(self) -> np.ndarray:
        """Setpoints ``(6,)`` rad that hold the snake straight."""
        return np.zeros(N_JOINTS)

    def initial_state(self, rng: np.random.Generator | None = None) -> np.ndarray:
        """Zero amplitudes, left phases 0 and right phases π (plus N(0, 0.1) rad noise if rng)."""
        n = self.network.n_oscillators
        state = np.zeros(3 * n)
        state[N_JOINTS:n] = np.pi
        if rng is not None:
            state[:n] += rng.normal(0.0, 0.1, n)
        return state

    def drive(self, params: np.ndarray) -> OscillatorDrive:
        params = np.atleast_2d(params)
        nu, dphi, a_l, a_r, alpha, dphi_grad, _bias, lr_phase, head_gain = params.T
        batch = params.shape[0]
        k = np.arange(N_JOINTS)
        gain = 1.0 + alpha[:, None] * (2.0 * k[None, :] / (N_JOINTS - 1) - 1.0)
        gain[:, 0] *= head_gain
        amplitude = np.concatenate([gain * a_l[:, None], gain * a_r[:, None]], axis=1)
        bias = np.zeros((batch, 2 * N_JOINTS, 2 * N_JOINTS))
        for side in (0, N_JOINTS):
            for j in range(N_JOINTS - 1):
                lag = dphi + dphi_grad * (j - 2) / 2.0
                bias[:, side + j, side + j + 1] = lag
                bias[:, side + j + 1, side + j] = -lag
        for j in range(N_JOINTS):
            bias[:, j, N_JOINTS + j] = np.pi + lr_phase
            bias[:, N_JOINTS + j, j] = -(np.pi + lr_phase)
        frequency = np.repeat(nu[:, None], 2 * N_JOINTS, axis=1)
        return OscillatorDrive(frequency, amplitude, bias)

    def setpoints(self, theta: np.ndarray, r: np.ndarray, params: np.ndarray) -> np.ndarray:
        """Joint setpoints ``(B, n_steps, 6)`` rad: x_L,k − x_R,k + bias."""
        x = oscillator_output(theta, r)
        return x[:, :, :N_JOINTS] - x[:, :, N_JOINTS:] + params[:, 6][:, None, None]

    def run(
        self, state0: np.ndarray, params: np.ndarray, n_steps: int, dt_s: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """Setpoints ``(B, n_steps, 6)`` rad at t = k·dt and the final CPG state ``(B, 36)``.

        The batch switches to the analytic limit cycle when *every* row has locked
        (`OscillatorNetwork.run`), as when the committed snake7 results were made; `run_each`
        is the row-by-row run (the same numbers for one row)."""
        params = np.atleast_2d(params)
        state0 = np.atleast_2d(state0)
        theta, r, final = self.network.run(state0, self.drive(params), n_steps, dt_s)
        return self.setpoints(theta, r, params), final
