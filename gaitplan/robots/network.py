"""What a robot file says about its phase-oscillator network and its model edits: plain records.

`gaitplan.cpg.network.NetworkCPG` runs a `NetworkSpec`; `RobotSpec.mjcf_text` applies `ModelEdits`.
Expressions are `gaitplan.robots.expressions.Expression` of the robot's parameter names.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

from gaitplan.robots.expressions import Expression


@dataclass(frozen=True)
class OscillatorSpec:
    """One phase oscillator: frequency (Hz) and target amplitude expressions, start phase (rad)."""

    name: str
    frequency_hz: Expression
    amplitude: Expression
    initial_phase_rad: float = 0.0


@dataclass(frozen=True)
class CouplingSpec:
    """A bidirectional coupling of oscillators `a` and `b`; on the limit cycle θ_b − θ_a = bias."""

    a: str
    b: str
    phase_bias_rad: Expression


@dataclass(frozen=True)
class OutputSpec:
    """Actuator setpoint = offset + gain · r · cos θ of one oscillator (offset an expression);
    `oscillator` None: a constant output, the offset alone."""

    actuator: str
    oscillator: str | None
    offset: Expression
    gain: float = 1.0


@dataclass(frozen=True)
class NetworkSpec:
    """The general CPG kind: oscillators, couplings and one output per actuator (actuator order)."""

    oscillators: tuple[OscillatorSpec, ...]
    couplings: tuple[CouplingSpec, ...]
    outputs: tuple[OutputSpec, ...]
    coupling_weight_per_s: float = 10.0
    amplitude_rate_per_s: float = 20.0
    initial_phase_noise_rad: float = 0.1


@dataclass(frozen=True)
class PDServos:
    """Torque motors turned into PD servos: τ = kp (q* − q) − kd q̇, clipped to ±torque_limit.

    `torque_limit_N_m` None keeps each motor's own limit, |gear| × its control limit.
    The setpoint q* (rad) is the control, limited to the joint's range.
    """

    kp_N_m_rad: float
    kd_N_m_s_rad: float
    torque_limit_N_m: float | None = None


@dataclass(frozen=True, repr=False)
class ModelEdits:
    """MjSpec edits applied to the MJCF before compiling, each stated in the robot file."""

    name_actuators_after_joints: bool = False
    pd_servos: PDServos | None = None
    add_reference_sensors: bool = False  # framepos com_<b>, framexaxis xaxis_<b>, framezaxis up_<b>
    timestep_s: float | None = None
    integrator: str | None = None
    remove_bodies: tuple[str, ...] = ()  # deleted with their subtrees and what refers to them
    torque_fraction: bool = False  # the torque drive: motor controls scaled to [-1, 1]

    def __repr__(self) -> str:
        # the model hash reads this repr: the edits added after the first libraries were built
        # appear only when used, so those libraries' hashes stay valid
        shown = [f.name for f in fields(self) if f.name not in _LATER_EDITS]
        shown += [n for n in _LATER_EDITS if getattr(self, n) != _DEFAULTS[n]]
        return f"ModelEdits({', '.join(f'{n}={getattr(self, n)!r}' for n in shown)})"


_LATER_EDITS = ("remove_bodies", "torque_fraction")
_DEFAULTS = {"remove_bodies": (), "torque_fraction": False}
