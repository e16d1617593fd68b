"""Network of coupled phase oscillators with amplitude dynamics, integrated as ODEs.

The model of Ijspeert & Crespi (2007) / Crespi & Ijspeert (2008), for oscillator i:

    dθ_i/dt = 2π ν_i + w Σ_j C_ij sin(θ_j − θ_i − Φ_ij)
    d²r_i/dt² = a (a/4 (R_i − r_i) − dr_i/dt)
    x_i = r_i (1 + cos θ_i)

C is a fixed 0/1 coupling matrix, Φ the (parameter dependent) phase biases, R the target
amplitudes. The coupling does not scale with r_j, so chains lock in phase at every amplitude,
zero included. With consistent biases the limit cycle has dθ_i/dt = 2πν and r_i = R_i exactly;
once every oscillator in a batch is there (to `lock_tolerance`, checked every 5 steps), the rest of the horizon is
filled analytically, which makes a 20 s control sequence cost about a millisecond.

State layout per batch row: [θ (N), r (N), dr/dt (N)], shape ``(3N,)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class OscillatorDrive:
    """What a parameter vector asks of the network: ν ``(B, N)`` Hz, R ``(B, N)``, Φ ``(B, N, N)`` rad."""

    frequency_hz: np.ndarray
    amplitude: np.ndarray
    phase_bias_rad: np.ndarray


class OscillatorNetwork:
    """Integrates a batch of identical networks for a horizon of fixed physics steps."""

    def __init__(
        self,
        coupling: np.ndarray,
        coupling_weight_per_s: float = 10.0,
        amplitude_rate_per_s: float = 20.0,
        internal_step_s: float = 0.04,
        lock_tolerance: float = 1e-6,
    ) -> None:
        self.coupling = np.asarray(coupling, dtype=float)
        self.n_oscillators = self.coupling.shape[0]
        self.coupling_weight_per_s = coupling_weight_per_s
        self.amplitude_rate_per_s = amplitude_rate_per_s
        self.internal_step_s = internal_step_s
        self.lock_tolerance = lock_tolerance

    @property
    def state_size(self) -> int:
        return 3 * self.n_oscillators

    def _derivatives(self, state: np.ndarray, drive: OscillatorDrive) -> np.ndarray:
        n = self.n_oscillators
        theta, r, dr = state[:, :n], state[:, n : 2 * n], state[:, 2 * n :]
        a = self.amplitude_rate_per_s
        diff = theta[:, None, :] - theta[:, :, None] - drive.phase_bias_rad
        coupling = self.coupling_weight_per_s * np.einsum("ij,bij->bi", self.coupling, np.sin(diff))
        dtheta = 2.0 * np.pi * drive.frequency_hz + coupling
        ddr = a * (0.25 * a * (drive.amplitude - r) - dr)
        return np.concatenate([dtheta, dr, ddr], axis=1)

    def _rk4(self, state: np.ndarray, drive: OscillatorDrive, h: float) -> np.ndarray:
        k1 = self._derivatives(state, drive)
        k2 = self._derivatives(state + 0.5 * h * k1, drive)
        k3 = self._derivatives(state + 0.5 * h * k2, drive)
        k4 = self._derivatives(state + h * k3, drive)
        return state + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)

    def _locked(self, state: np.ndarray, drive: OscillatorDrive) -> bool:
        n = self.n_oscillators
        deriv = self._derivatives(state, drive)
        phase_error = np.abs(deriv[:, :n] - 2.0 * np.pi * drive.frequency_hz).max()
        amplitude_error = np.abs(state[:, n : 2 * n] - drive.amplitude).max()
        rate_error = np.abs(state[:, 2 * n :]).max()
        return max(phase_error, amplitude_error, rate_error) < self.lock_tolerance

    def run(
        self, state0: np.ndarray, drive: OscillatorDrive, n_steps: int, dt_s: float
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Phases and amplitudes at t = k·dt for k < n_steps, and the state at n_steps·dt.

        Returns ``theta (B, n_steps, N)``, ``r (B, n_steps, N)``, ``final_state (B, 3N)``.
        """
        state = np.array(state0, dtype=float, copy=True)
        horizon_s = n_steps * dt_s
        times = [0.0]
        states = [state]
        t = 0.0
        locked_at = 0.0 if self._locked(state, drive) else None
        check_every = 5
        while locked_at is None and t < horizon_s - 1e-12:
            h = min(self.internal_step_s, horizon_s - t)
            state = self._rk4(state, drive, h)
            t += h
            times.append(t)
            states.append(state)
            if len(times) % check_every == 0 and self._locked(state, drive):
                locked_at = t
                break
        coarse_t = np.array(times)
        coarse = np.stack(states, axis=1)  # (B, n_coarse, 3N)
        return self._sample(coarse_t, coarse, state, locked_at, drive, n_steps, dt_s)

    def _sample(self, coarse_t, coarse, state, locked_at, drive, n_steps, dt_s):
        """Fine-grid phases and amplitudes from the coarse RK4 states, analytic after a lock."""
        n = self.n_oscillators
        horizon_s = n_steps * dt_s
        fine_t = np.arange(n_steps) * dt_s
        theta = np.empty((state.shape[0], n_steps, n))
        r = np.empty_like(theta)
        end_t = coarse_t[-1] if locked_at is None else locked_at
        integrated = fine_t < end_t - 1e-12 if locked_at is not None else fine_t <= end_t + 1e-12
        if integrated.any():
            idx = np.searchsorted(coarse_t, fine_t[integrated], side="right") - 1
            idx = np.clip(idx, 0, len(coarse_t) - 2)
            span = coarse_t[idx + 1] - coarse_t[idx]
            frac = ((fine_t[integrated] - coarse_t[idx]) / span)[None, :, None]
            lo, hi = coarse[:, idx, :], coarse[:, idx + 1, :]
            blend = lo + (hi - lo) * frac
            theta[:, integrated] = blend[:, :, :n]
            r[:, integrated] = blend[:, :, n : 2 * n]

        final = state
        if locked_at is not None:
            omega = 2.0 * np.pi * drive.frequency_hz  # (B, N)
            rest = ~integrated
            dt_rest = fine_t[rest] - locked_at
            theta[:, rest] = state[:, None, :n] + omega[:, None, :] * dt_rest[None, :, None]
            r[:, rest] = state[:, None, n : 2 * n]
            final = state.copy()
            final[:, :n] = state[:, :n] + omega * (horizon_s - locked_at)
            final[:, 2 * n :] = 0.0
        return theta, r, final

    def _rows_locked(self, state: np.ndarray, drive: OscillatorDrive) -> np.ndarray:
        """`_locked` per batch row, ``(B,)`` bool."""
        n = self.n_oscillators
        deriv = self._derivatives(state, drive)
        phase_error = np.abs(deriv[:, :n] - 2.0 * np.pi * drive.frequency_hz).max(axis=1)
        amplitude_error = np.abs(state[:, n : 2 * n] - drive.amplitude).max(axis=1)
        rate_error = np.abs(state[:, 2 * n :]).max(axis=1)
        return (
            np.maximum(np.maximum(phase_error, amplitude_error), rate_error) < self.lock_tolerance
        )

    def run_rows(
        self, state0: np.ndarray, drive: OscillatorDrive, n_steps: int, dt_s: float
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """`run` applied to every batch row on its own, vectorised: each row switches to its
        analytic limit cycle when *it* locks, so a row's result never depends on the others
        (`run` switches when the whole batch has locked). Same returns as `run`; one `state0`
        ``(3N,)`` is broadcast to every row of `drive`."""
        rows = drive.frequency_hz.shape[0]
        state = np.array(np.broadcast_to(np.atleast_2d(state0), (rows, self.state_size)), float)
        batch = state.shape[0]
        horizon_s = n_steps * dt_s
        times = [0.0]
        states = [state]
        t = 0.0
        locked_step = np.where(self._rows_locked(state, drive), 0, -1)
        check_every = 5
        while (locked_step < 0).any() and t < horizon_s - 1e-12:
            h = min(self.internal_step_s, horizon_s - t)
            state = self._rk4(state, drive, h)
            t += h
            times.append(t)
            states.append(state)
            if len(times) % check_every == 0:
                locked_step[(locked_step < 0) & self._rows_locked(state, drive)] = len(times) - 1
        coarse_t = np.array(times)
        coarse = np.stack(states, axis=1)
        out = []
        for i in range(batch):
            last = locked_step[i] if locked_step[i] >= 0 else len(times) - 1
            row_drive = OscillatorDrive(
                drive.frequency_hz[i : i + 1],
                drive.amplitude[i : i + 1],
                drive.phase_bias_rad[i : i + 1],
            )
            locked_at = coarse_t[last] if locked_step[i] >= 0 else None
            out.append(
                self._sample(
                    coarse_t[: last + 1],
                    coarse[i : i + 1, : last + 1],
                    coarse[i : i + 1, last],
                    locked_at,
                    row_drive,
                    n_steps,
                    dt_s,
                )
            )
        return tuple(np.concatenate([o[k] for o in out]) for k in range(3))


def oscillator_output(theta: np.ndarray, r: np.ndarray) -> np.ndarray:
    """x = r (1 + cos θ), elementwise."""
    return r * (1.0 + np.cos(theta))


class OscillatorCPG:
    """A CPG whose setpoints are read off one `OscillatorNetwork`: subclasses set `network` and
    define `drive` (parameters → what they ask of the network) and `setpoints`."""

    network: OscillatorNetwork

    @property
    def state_size(self) -> int:
        return self.network.state_size

    def drive(self, params: np.ndarray) -> OscillatorDrive:
        raise NotImplementedError

    def setpoints(self, theta: np.ndarray, r: np.ndarray, params: np.ndarray) -> np.ndarray:
        """Setpoints ``(B, n_steps, n_outputs)`` from phases and amplitudes ``(B, n_steps, N)``."""
        raise NotImplementedError

    def run_each(
        self, state0: np.ndarray, params: np.ndarray, n_steps: int, dt_s: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """Setpoints ``(B, n_steps, n_outputs)`` at t = k·dt and the final CPG state ``(B, 3N)``,
        each row exactly what a run of that row alone gives (`OscillatorNetwork.run_rows`: a
        row switches to its analytic limit cycle when *it* locks). `state0` is ``(3N,)`` or
        ``(B, 3N)``."""
        params = np.atleast_2d(params)
        theta, r, final = self.network.run_rows(state0, self.drive(params), n_steps, dt_s)
        return self.setpoints(theta, r, params), final

    def run(
        self, state0: np.ndarray, params: np.ndarray, n_steps: int, dt_s: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """`run_each`: with a batch-wide switch to the analytic limit cycle a row would depend
        on its neighbours, and a flopping robot amplifies that 1e-7 difference."""
        return self.run_each(state0, params, n_steps, dt_s)
