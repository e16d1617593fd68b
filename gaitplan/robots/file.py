"""Robot definition files (YAML): the one way a robot enters gaitplan.

`load_robot_file(path)` reads a file with `gaitplan.files.load_yaml`, validates it with the one
validator (`gaitplan.validation`), checks its names against the compiled MJCF and returns the
in-memory `RobotSpec`. Every failure is one line naming the file and the key. The format is
documented in the README's "Robots" section; `scenarios/ant/robot.yaml` is a worked example.
"""

from __future__ import annotations

import dataclasses
import os
from pathlib import Path
from typing import Annotated, Literal

import mujoco
import numpy as np
from pydantic import Field, StringConstraints, field_validator, model_validator

from gaitplan.errors import InputError
from gaitplan.files import load_yaml
from gaitplan.robots.cpg_kinds import NETWORK_KIND, check_cpg_kind
from gaitplan.robots.edits import (
    INTEGRATORS,
    actuator_kind,
    actuators_removed_with,
    load_mjspec,
    missing_actuator,
    mjcf_error_line,
)
from gaitplan.robots.expressions import parse_expression
from gaitplan.robots.network import (
    CouplingSpec,
    ModelEdits,
    NetworkSpec,
    OscillatorSpec,
    OutputSpec,
    PDServos,
)
from gaitplan.robots.packages import package_file
from gaitplan.robots.roots import find_roots
from gaitplan.robots.spec import (
    SAMPLE_STRIDE_STEPS,
    HeadingKind,
    ParamSpec,
    RobotSpec,
    StabilitySpec,
    whole_samples,
)
from gaitplan.validation import FileModel, validate

__all__ = ["load_robot_file"]

# bounds on the work one evaluation may ask for (the shipped robots use a small part of each)
MAX_STEPS_PER_EVALUATION = 100_000  # physics steps over all starts (memory: a state per step)
MAX_OSCILLATORS = 256
MAX_COUPLINGS = 4096  # every ordered pair of 64 oscillators
MIN_MEASURE_MARGIN_S = 0.5  # two transition windows, 0.25 s apart, and three yaw windows

Name = Annotated[str, StringConstraints(min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_.-]+$")]
Text = Annotated[str, StringConstraints(min_length=1, max_length=2000)]
Duration = Annotated[float, Field(gt=0, le=3600)]
MAX_BEHAVIOUR_CELLS = 1000  # yaw-rate bins × speed bins (a builder keeps one node per cell)
Gain = Annotated[float, Field(ge=0, le=1e9)]
ExpressionText = str | float | int


class _Resource(FileModel):
    package: Name
    resource: Annotated[str, StringConstraints(min_length=1, max_length=1000)]


class _Param(FileModel):
    name: Name
    unit: Annotated[str, StringConstraints(min_length=1, max_length=20)]
    low: float
    high: float
    default: float
    doc: Text

    @model_validator(mode="after")
    def _bounds(self) -> _Param:
        if not self.low < self.high:
            raise ValueError(f"low {self.low:g} must be below high {self.high:g}")
        if not self.low <= self.default <= self.high:
            raise ValueError(
                f"default {self.default:g} is outside the bounds [{self.low:g}, {self.high:g}]"
            )
        return self


class _Stability(FileModel):
    min_forward_velocity_m_s: float
    max_yaw_rate_deviation_deg_s: Annotated[float, Field(gt=0)]
    min_up_z: Annotated[float, Field(ge=-1, le=1)]


class _Drive(FileModel):
    kind: Literal["position-servos", "pd-on-torque-motors", "torque"]
    kp_N_m_rad: Gain | None = None
    kd_N_m_s_rad: Gain | None = None
    torque_limit_N_m: Annotated[float, Field(gt=0)] | None = None

    @model_validator(mode="after")
    def _gains(self) -> _Drive:
        pd = self.kind == "pd-on-torque-motors"
        for key in ("kp_N_m_rad", "kd_N_m_s_rad"):
            if pd and getattr(self, key) is None:
                raise ValueError(f"kind pd-on-torque-motors needs {key}")
        if not pd and any(
            v is not None for v in (self.kp_N_m_rad, self.kd_N_m_s_rad, self.torque_limit_N_m)
        ):
            raise ValueError(
                "gains are for kind pd-on-torque-motors; position servos keep the MJCF's, "
                "and the torque drive has none"
            )
        return self


class _ModelEdits(FileModel):
    name_actuators_after_joints: bool = False
    add_reference_sensors: bool = False
    timestep_s: Annotated[float, Field(gt=0, le=0.1)] | None = None
    integrator: Literal[tuple(INTEGRATORS)] | None = None  # type: ignore[valid-type]
    remove_bodies: Annotated[list[Name], Field(max_length=1000)] = []


class _Oscillator(FileModel):
    name: Name
    frequency_hz: ExpressionText
    amplitude: ExpressionText
    initial_phase_rad: Annotated[float, Field(ge=-100, le=100)] = 0.0


class _Coupling(FileModel):
    a: Name
    b: Name
    phase_bias_rad: ExpressionText


class _Output(FileModel):
    actuator: Name
    oscillator: Name | None = None  # none: a constant output, the offset alone
    offset: ExpressionText = 0.0
    gain: Annotated[float, Field(ge=-1e6, le=1e6)] | None = None

    @model_validator(mode="after")
    def _constant(self) -> _Output:
        if self.oscillator is None and self.gain is not None:
            raise ValueError("gain needs an oscillator (without one the output is the offset)")
        return self


class _Network(FileModel):
    oscillators: Annotated[list[_Oscillator], Field(min_length=1, max_length=MAX_OSCILLATORS)]
    couplings: Annotated[list[_Coupling], Field(max_length=MAX_COUPLINGS)] = []
    outputs: Annotated[list[_Output], Field(min_length=1, max_length=1000)]
    coupling_weight_per_s: Annotated[float, Field(gt=0, le=1e4)] = 10.0
    amplitude_rate_per_s: Annotated[float, Field(gt=0, le=1e4)] = 20.0
    initial_phase_noise_rad: Annotated[float, Field(ge=0, le=10)] = 0.1


class _Cpg(FileModel):
    kind: Name
    network: _Network | None = None


class _RobotFile(FileModel):
    name: Name
    description: Text
    mjcf: Annotated[str, StringConstraints(min_length=1, max_length=4096)] | _Resource
    actuators: Annotated[list[Name], Field(min_length=1, max_length=1000)]
    drive: _Drive
    model_edits: _ModelEdits = _ModelEdits()
    reference_bodies: Annotated[list[Name], Field(min_length=1, max_length=1000)]
    reference_point: Text
    heading: Text
    heading_kind: Literal["body-axes", "travel-direction"] = "body-axes"
    heading_window_s: Duration | None = None
    cpg: _Cpg
    params: Annotated[list[_Param], Field(min_length=1, max_length=100)]
    yaw_rate_bin_edges_deg_s: Annotated[list[float], Field(min_length=2, max_length=1000)]
    speed_bin_edges_m_s: Annotated[list[float], Field(min_length=2, max_length=100)] | None = None
    stability: _Stability
    settle_duration_s: Duration
    measure_duration_s: Duration
    primitive_duration_s: Duration
    short_primitive_durations_s: Annotated[list[Duration], Field(max_length=16)] = []
    rest_settle_s: Duration = 1.0
    n_starts: Annotated[int, Field(ge=1, le=100)] = 1
    footprint_radius_m: Annotated[float, Field(gt=0, le=1000)]
    integrator: Literal[tuple(INTEGRATORS)]  # type: ignore[valid-type]
    # The physics step has one home, the MJCF's <option timestep> (or model_edits.timestep_s,
    # which changes it); this key, once a checked copy of it, is refused with that reason.
    timestep_s: float | None = None

    @field_validator("timestep_s")
    @classmethod
    def _no_copy(cls, value: float | None) -> None:
        if value is not None:
            raise ValueError(
                "is not a robot file key: the step is the MJCF's <option timestep> "
                "(model_edits.timestep_s changes it); drop the key"
            )

    @field_validator("yaw_rate_bin_edges_deg_s", "speed_bin_edges_m_s")
    @classmethod
    def _increasing(cls, edges: list[float] | None) -> list[float] | None:
        if edges is not None and any(b <= a for a, b in zip(edges, edges[1:])):
            raise ValueError("must be strictly increasing")
        return edges

    @model_validator(mode="after")
    def _unique(self) -> _RobotFile:
        for key, names in (
            ("params", [p.name for p in self.params]),
            ("actuators", self.actuators),
        ):
            dup = {n for n in names if names.count(n) > 1}
            if dup:
                raise ValueError(f"{key} names must be unique, {sorted(dup)[0]!r} repeats")
        if self.heading_kind == "travel-direction" and self.heading_window_s is None:
            raise ValueError("heading_kind travel-direction needs heading_window_s")
        if self.measure_duration_s < self.primitive_duration_s + MIN_MEASURE_MARGIN_S:
            raise ValueError(
                f"measure_duration_s {self.measure_duration_s:g} must be at least "
                f"primitive_duration_s + {MIN_MEASURE_MARGIN_S:g} s (two primitive windows to "
                "estimate a transition)"
            )
        if self.speed_bin_edges_m_s is not None:
            cells = (len(self.yaw_rate_bin_edges_deg_s) - 1) * (len(self.speed_bin_edges_m_s) - 1)
            if cells > MAX_BEHAVIOUR_CELLS:
                raise ValueError(
                    f"speed_bin_edges_m_s: {cells} behaviour cells (yaw-rate bins × speed bins), "
                    f"over the limit of {MAX_BEHAVIOUR_CELLS}"
                )
        short = self.short_primitive_durations_s
        if short != sorted(set(short)) or any(d >= self.primitive_duration_s for d in short):
            raise ValueError(
                f"short_primitive_durations_s {short} must be ascending, each shorter than "
                f"primitive_duration_s {self.primitive_duration_s:g}"
            )
        return self


def _check_timing(f: _RobotFile, timestep_s: float, where: str) -> None:
    """Durations the evaluator can measure at the model's step `timestep_s`, and at most
    `MAX_STEPS_PER_EVALUATION` steps (checked before any simulation)."""
    sample_s = SAMPLE_STRIDE_STEPS * timestep_s
    durations = [
        (key, getattr(f, key))
        for key in ("settle_duration_s", "measure_duration_s", "primitive_duration_s")
    ]
    durations += [
        (f"short_primitive_durations_s[{k}]", d)
        for k, d in enumerate(f.short_primitive_durations_s)
    ]
    for key, duration_s in durations:
        if not whole_samples(duration_s, sample_s):
            raise InputError(
                f"{where}: {key} {duration_s:g} must be a whole number of samples "
                f"({SAMPLE_STRIDE_STEPS} steps of the model's timestep {timestep_s:g} s = "
                f"{sample_s:g} s)"
            )
    steps = f.n_starts * (f.settle_duration_s + f.measure_duration_s) / timestep_s
    if steps > MAX_STEPS_PER_EVALUATION:
        raise InputError(
            f"{where}: an evaluation would take n_starts x (settle_duration_s + "
            f"measure_duration_s) / the model's timestep = {steps:.3g} physics steps, over the "
            f"limit of {MAX_STEPS_PER_EVALUATION:,} (snake7: 3,200; superball: 4,800)"
        )
    if f.rest_settle_s / timestep_s > MAX_STEPS_PER_EVALUATION:
        raise InputError(
            f"{where}: rest_settle_s / the model's timestep = {f.rest_settle_s / timestep_s:.3g} "
            f"steps, over the limit of {MAX_STEPS_PER_EVALUATION:,}"
        )


def load_robot_file(path: str | Path, source: str = "file") -> RobotSpec:
    """The RobotSpec a robot file describes; InputError naming the file and key otherwise.

    `source` is what `gaitplan robots` shows: built-in, file or plugin.
    """
    path = Path(path)
    where = str(path)
    f = validate(_RobotFile, load_yaml(path, error=InputError), where, InputError)
    absolute = Path(os.path.abspath(path))
    mjcf_package, mjcf_file = _mjcf_location(f.mjcf, absolute.parent, where)
    param_names = [p.name for p in f.params]
    network = _network(f, param_names, where)
    actuators, network = _without_removed(f, network, mjcf_package, mjcf_file, where)
    spec = RobotSpec(
        name=f.name,
        description=f.description,
        mjcf_file=mjcf_file,
        mjcf_package=mjcf_package,
        cpg=f.cpg.kind,
        actuators=actuators,
        reference_bodies=tuple(f.reference_bodies),
        reference_point=f.reference_point,
        heading=f.heading,
        params=tuple(ParamSpec(p.name, p.unit, p.low, p.high, p.default, p.doc) for p in f.params),
        yaw_rate_bin_edges_deg_s=tuple(float(e) for e in f.yaw_rate_bin_edges_deg_s),
        stability=StabilitySpec(
            min_forward_velocity_m_s=f.stability.min_forward_velocity_m_s,
            max_yaw_rate_deviation_deg_s=f.stability.max_yaw_rate_deviation_deg_s,
            min_up_z=f.stability.min_up_z,
        ),
        settle_duration_s=f.settle_duration_s,
        measure_duration_s=f.measure_duration_s,
        primitive_duration_s=f.primitive_duration_s,
        short_primitive_durations_s=tuple(f.short_primitive_durations_s),
        speed_bin_edges_m_s=tuple(float(e) for e in f.speed_bin_edges_m_s or ()),
        footprint_radius_m=f.footprint_radius_m,
        rest_settle_s=f.rest_settle_s,
        heading_kind=HeadingKind(f.heading_kind),
        heading_window_s=f.heading_window_s,
        n_starts=f.n_starts,
        cpg_network=network,
        model_edits=_model_edits(f),
        source=source,
        definition_file=str(absolute),
    )
    model = _compile(spec, where)
    _check_timing(f, float(model.opt.timestep), where)
    _check_names(spec, model, f, where)
    find_roots(model, where)
    return spec


def _without_removed(f: _RobotFile, network, package, file, where: str):
    """The actuators and network outputs that remain after `model_edits.remove_bodies`: an
    actuator on a removed joint leaves both (its oscillators stay, still coupled)."""
    if not f.model_edits.remove_bodies:
        return tuple(f.actuators), network
    path = Path(file)  # `_mjcf_location` gives a package's file as its path
    gone = actuators_removed_with(
        path,
        f.model_edits.remove_bodies,
        f.model_edits.name_actuators_after_joints,
        f.reference_bodies,
        where,
    )
    kept = tuple(a for a in f.actuators if a not in gone)
    if not kept:
        raise InputError(
            f"{where}: model_edits.remove_bodies removes every actuator the CPG drives"
        )
    if gone & set(f.actuators) and network is None:
        raise InputError(
            f"{where}: model_edits.remove_bodies removes actuators "
            f"{', '.join(sorted(gone & set(f.actuators)))}, which cpg.kind {f.cpg.kind} cannot "
            f"leave out (a {NETWORK_KIND} can)"
        )
    if network is not None:
        outputs = tuple(o for o in network.outputs if o.actuator not in gone)
        network = dataclasses.replace(network, outputs=outputs)
    return kept, network


def _mjcf_location(mjcf, base: Path, where: str) -> tuple[str | None, str]:
    """(None, absolute path) of the MJCF, a package's file or a path; InputError if missing."""
    if isinstance(mjcf, _Resource):  # located without importing the package
        return None, str(package_file(mjcf.package, mjcf.resource, where))
    file = Path(mjcf)
    file = file if file.is_absolute() else base / file
    if not file.is_file():
        raise InputError(
            f"{where}: mjcf {mjcf!r} is not a file (paths are relative to the robot file)"
        )
    return None, str(file)


def _model_edits(f: _RobotFile) -> ModelEdits | None:
    e = f.model_edits
    pd = None
    if f.drive.kind == "pd-on-torque-motors":
        pd = PDServos(f.drive.kp_N_m_rad, f.drive.kd_N_m_s_rad, f.drive.torque_limit_N_m)
    edits = ModelEdits(
        name_actuators_after_joints=e.name_actuators_after_joints,
        pd_servos=pd,
        add_reference_sensors=e.add_reference_sensors,
        timestep_s=e.timestep_s,
        integrator=e.integrator,
        remove_bodies=tuple(e.remove_bodies),
        torque_fraction=f.drive.kind == "torque",
    )
    return None if edits == ModelEdits() else edits


def _network(f: _RobotFile, names: list[str], where: str) -> NetworkSpec | None:
    check_cpg_kind(f.cpg.kind, where)
    n = f.cpg.network
    if f.cpg.kind != NETWORK_KIND:
        if n is not None:
            raise InputError(f"{where}: cpg.network is only for cpg.kind {NETWORK_KIND}")
        return None
    if n is None:
        raise InputError(f"{where}: cpg.network is missing (cpg.kind {NETWORK_KIND} needs it)")

    corners = {  # each parameter at its low, its default and its high
        p.name: np.array([p.low, p.default, p.high], dtype=float) for p in f.params
    }

    def expr(value, key: str):
        try:
            parsed = parse_expression(value, names)
            parsed.check_finite(corners)
            return parsed
        except ValueError as exc:
            raise InputError(f"{where}: cpg.network.{key} {exc}") from None

    oscillators = tuple(
        OscillatorSpec(
            o.name,
            expr(o.frequency_hz, f"oscillators[{i}].frequency_hz"),
            expr(o.amplitude, f"oscillators[{i}].amplitude"),
            o.initial_phase_rad,
        )
        for i, o in enumerate(n.oscillators)
    )
    known = [o.name for o in oscillators]
    if len(set(known)) != len(known):
        raise InputError(f"{where}: cpg.network.oscillators names must be unique")

    def oscillator(name: str, key: str) -> str:
        if name not in known:
            raise InputError(
                f"{where}: cpg.network.{key} {name!r} is not an oscillator; "
                f"expected one of {', '.join(known)}"
            )
        return name

    couplings = tuple(
        CouplingSpec(
            oscillator(c.a, f"couplings[{i}].a"),
            oscillator(c.b, f"couplings[{i}].b"),
            expr(c.phase_bias_rad, f"couplings[{i}].phase_bias_rad"),
        )
        for i, c in enumerate(n.couplings)
    )
    outputs = tuple(
        OutputSpec(
            o.actuator,
            None if o.oscillator is None else oscillator(o.oscillator, f"outputs[{i}].oscillator"),
            expr(o.offset, f"outputs[{i}].offset"),
            1.0 if o.gain is None else o.gain,
        )
        for i, o in enumerate(n.outputs)
    )
    if [o.actuator for o in outputs] != list(f.actuators):
        raise InputError(
            f"{where}: cpg.network.outputs must name the actuators in order "
            f"({', '.join(f.actuators)}), got {', '.join(o.actuator for o in outputs)}"
        )
    return NetworkSpec(
        oscillators,
        couplings,
        outputs,
        n.coupling_weight_per_s,
        n.amplitude_rate_per_s,
        n.initial_phase_noise_rad,
    )


def _compile(spec: RobotSpec, where: str) -> mujoco.MjModel:
    if spec.model_edits is None:
        load_mjspec(spec.mjcf_path(), where)  # a file that does not parse: MuJoCo's message
        try:
            return mujoco.MjModel.from_xml_string(spec.mjcf_text())
        except Exception as exc:
            raise InputError(f"{where}: mjcf does not compile: {mjcf_error_line(exc)}") from None
    try:
        return mujoco.MjModel.from_xml_string(spec.mjcf_text())
    except ValueError as exc:  # MjSpec's XML of an edited model MuJoCo's compiler refuses
        raise InputError(
            f"{where}: mjcf does not compile after the model edits: {mjcf_error_line(exc)}"
        ) from None


def _check_names(spec: RobotSpec, model: mujoco.MjModel, f: _RobotFile, where: str) -> None:
    def exists(kind: mujoco.mjtObj, name: str) -> bool:
        return mujoco.mj_name2id(model, kind, name) >= 0

    unnamed = sum(1 for a in range(model.nu) if not model.actuator(a).name)
    for i, name in enumerate(spec.actuators):
        if not exists(mujoco.mjtObj.mjOBJ_ACTUATOR, name):
            naming = f.model_edits.name_actuators_after_joints
            raise InputError(missing_actuator(name, i, unnamed, naming, where))
        a = model.actuator(name).id
        kind = actuator_kind(
            model.actuator_gaintype[a],
            model.actuator_biastype[a],
            model.actuator_dyntype[a],
            model.actuator_gainprm[a],
            model.actuator_biasprm[a],
        )
        if f.drive.kind == "position-servos" and kind != "position servo":
            hint = (
                "; a torque motor takes drive.kind pd-on-torque-motors (CPG setpoints in rad) or "
                "torque (CPG output = torque fraction)"
                if kind == "torque motor"
                else ""
            )
            raise InputError(
                f"{where}: drive.kind position-servos: actuators[{i}] {name!r} is a {kind}, "
                f"not a position servo{hint}"
            )
    for i, name in enumerate(spec.reference_bodies):
        if not exists(mujoco.mjtObj.mjOBJ_BODY, name):
            raise InputError(f"{where}: reference_bodies[{i}] {name!r} is not a body of the MJCF")
        for prefix in ("com_", "xaxis_", "up_"):
            if prefix == "xaxis_" and spec.heading_kind is not HeadingKind.BODY_AXES:
                continue
            if prefix == "up_" and i > 0:  # the tilt is read from the first reference body
                continue
            if not exists(mujoco.mjtObj.mjOBJ_SENSOR, prefix + name):
                raise InputError(
                    f"{where}: reference_bodies[{i}]: the MJCF has no sensor {prefix + name!r} "
                    f"(model_edits.add_reference_sensors: true adds them)"
                )
    runs = {int(v): k for k, v in INTEGRATORS.items()}.get(int(model.opt.integrator), "another")
    if runs != f.integrator:
        raise InputError(
            f"{where}: integrator: the model runs {runs}, "
            f"the file says {f.integrator} (model_edits.integrator changes the model's)"
        )
