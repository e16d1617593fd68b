"""The general CPG kind: a phase-oscillator network described in the robot file (`NetworkSpec`).

Oscillator i runs the `OscillatorNetwork` dynamics with frequency ν_i and target amplitude R_i
(expressions of the parameters) and, for every coupling (a, b) of the file, C_ab = C_ba = 1 with
phase biases Φ_ab = bias, Φ_ba = −bias, so the limit cycle has θ_b − θ_a = bias. Actuator k is
driven by one oscillator: setpoint_k = offset_k + gain_k · r · cos θ (offset an expression),
or by none: a constant output, setpoint_k = offset_k.
So a new robot usually needs no Python: its file names the oscillators, couplings and outputs.
"""

from __future__ import annotations

import numpy as np

from gaitplan.cpg.oscillators import OscillatorCPG, OscillatorDrive, OscillatorNetwork
from gaitplan.robots.network import NetworkSpec


class NetworkCPG(OscillatorCPG):
    """Maps a robot's parameters to setpoints ``(n_actuators,)`` through its file's network."""

    def __init__(self, network: NetworkSpec, param_names: tuple[str, ...], defaults: np.ndarray):
        self.spec = network
        self.param_names = param_names
        self._defaults = np.asarray(defaults, dtype=float)
        names = [o.name for o in network.oscillators]
        index = {name: i for i, name in enumerate(names)}
        n = len(names)
        coupling = np.zeros((n, n))
        self._pairs = []
        for c in network.couplings:
            a, b = index[c.a], index[c.b]
            coupling[a, b] = coupling[b, a] = 1.0
            self._pairs.append((a, b, c.phase_bias_rad))
        # a constant output (no oscillator) reads oscillator 0 with gain 0: its offset alone
        self._output_oscillator = np.array([index.get(o.oscillator, 0) for o in network.outputs])
        self._gain = np.array([0.0 if o.oscillator is None else o.gain for o in network.outputs])
        self.n_outputs = len(network.outputs)
        self.network = OscillatorNetwork(
            coupling,
            coupling_weight_per_s=network.coupling_weight_per_s,
            amplitude_rate_per_s=network.amplitude_rate_per_s,
        )

    @classmethod
    def for_robot(cls, spec) -> NetworkCPG:
        """The CPG of kind ``phase-oscillator-network``: the robot file's network."""
        return cls(spec.cpg_network, spec.param_names, spec.default_params)

    def _values(self, params: np.ndarray) -> dict[str, np.ndarray]:
        return {name: params[:, i] for i, name in enumerate(self.param_names)}

    def _offsets(self, params: np.ndarray) -> np.ndarray:
        values, batch = self._values(params), params.shape[0]
        return np.stack([o.offset.evaluate(values, batch) for o in self.spec.outputs], axis=1)

    def rest_setpoints(self) -> np.ndarray:
        """The offsets at the default parameters ``(n_actuators,)``: zero amplitude."""
        return self._offsets(self._defaults[None, :])[0]

    def initial_state(self, rng: np.random.Generator | None = None) -> np.ndarray:
        """Zero amplitudes, the file's start phases (plus N(0, noise) rad each if rng)."""
        n = self.network.n_oscillators
        state = np.zeros(3 * n)
        state[:n] = [o.initial_phase_rad for o in self.spec.oscillators]
        if rng is not None:
            state[:n] += rng.normal(0.0, self.spec.initial_phase_noise_rad, n)
        return state

    def drive(self, params: np.ndarray) -> OscillatorDrive:
        params = np.atleast_2d(params)
        values, batch = self._values(params), params.shape[0]
        n = self.network.n_oscillators
        frequency = np.stack(
            [o.frequency_hz.evaluate(values, batch) for o in self.spec.oscillators], 1
        )
        amplitude = np.stack(
            [o.amplitude.evaluate(values, batch) for o in self.spec.oscillators], 1
        )
        bias = np.zeros((batch, n, n))
        for a, b, expression in self._pairs:
            value = expression.evaluate(values, batch)
            bias[:, a, b] = value
            bias[:, b, a] = -value
        return OscillatorDrive(frequency, amplitude, bias)

    def setpoints(self, theta: np.ndarray, r: np.ndarray, params: np.ndarray) -> np.ndarray:
        """Setpoints ``(B, n_steps, n_actuators)``: offset + gain · r · cos θ of each output's
        oscillator."""
        k = self._output_oscillator
        swing = r[:, :, k] * np.cos(theta[:, :, k])
        return self._offsets(params)[:, None, :] + self._gain[None, None, :] * swing
