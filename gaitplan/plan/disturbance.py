"""Disturbances: how the world a plan is executed in differs from the model it was planned in.

A disturbance file (YAML, `load_disturbance`) states distributions; `draw_disturbance` samples
one concrete world from it for draw k of a run, from ``SeedSequence([seed, k])``, so draw k is
the same whatever else the run does. The planner never sees a draw: it plans in the nominal
model; only the executed robot (`gaitplan.plan.closed_loop.RobotRun`) lives in it.

Keys (every one optional; absent means "as the model"):

- ``start``: σ of the start pose error, ``sigma_x_m``, ``sigma_y_m``, ``sigma_theta_rad``.
- ``friction_scale: [lo, hi]``: every geom's sliding friction × one factor, uniform in the range
  (MuJoCo takes the larger of two geoms' coefficients, so contacts scale by the factor).
- ``actuator_scale: [lo, hi]``: each driven actuator's strength (its affine gain and bias: servo
  kp and kv, or a motor's gain) × its own factor, uniform in the range.
- ``mass_scale: [lo, hi]``: each robot body's mass and inertia × its own factor.
- ``control_noise``: σ of Gaussian noise added to every control at every physics step, as a
  fraction of the actuator's control range (clipped to the range).
- ``pose_noise``: σ of the pose the executor observes, ``sigma_xy_m``, ``sigma_theta_rad``.
- ``pushes``: horizontal pushes on the robot's first reference body, in a uniform random
  direction, ``force_per_kg_N`` (N per kg of robot mass, so one file suits robots of 1 and
  30 kg), ``duration_s`` and ``rate_hz`` (Poisson arrivals).
- ``world``: execute in another world than the scenario's (a preset or a world file).
- ``damage``: the robot is not the model — ``dead_actuators`` (no force), ``locked_joints`` (held
  at their reference position), ``cut_tendons`` (no stiffness, damping or limit; actuators on
  them dead) and ``removed_bodies`` (deleted with everything below them; the actuators that drove
  them become zero-gain placeholders, so the controller's outputs for them go nowhere). Names
  are checked against the robot when a run starts.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Annotated

import numpy as np
from pydantic import Field, StringConstraints, model_validator

from gaitplan.errors import InputError
from gaitplan.files import load_yaml, short
from gaitplan.validation import FileModel, validate
from gaitplan.worlds import World, load_world

__all__ = [
    "DISTURBANCE_PRESETS",
    "Damage",
    "Disturbance",
    "DisturbanceDraw",
    "draw_disturbance",
    "load_disturbance",
]

DISTURBANCE_PRESETS = ("none", "mild", "moderate", "severe")
MAX_DRAWS = 10_000

Sigma = Annotated[float, Field(ge=0, le=10.0)]
Scale = Annotated[float, Field(gt=0, le=100.0)]


class _Start(FileModel):
    sigma_x_m: Sigma = 0.0
    sigma_y_m: Sigma = 0.0
    sigma_theta_rad: Annotated[float, Field(ge=0, le=math.pi)] = 0.0


class _PoseNoise(FileModel):
    sigma_xy_m: Sigma = 0.0
    sigma_theta_rad: Annotated[float, Field(ge=0, le=math.pi)] = 0.0


class _Pushes(FileModel):
    force_per_kg_N: Annotated[float, Field(ge=0, le=1000.0)]
    duration_s: Annotated[float, Field(gt=0, le=60.0)]
    rate_hz: Annotated[float, Field(ge=0, le=100.0)]


ScaleRange = Annotated[list[Scale], Field(min_length=2, max_length=2)]


Names = Annotated[
    list[Annotated[str, StringConstraints(min_length=1, max_length=200)]], Field(max_length=1000)
]


class _Damage(FileModel):
    dead_actuators: Names = []
    locked_joints: Names = []
    cut_tendons: Names = []
    removed_bodies: Names = []


@dataclass(frozen=True)
class Damage:
    """What is broken: names of actuators, joints, tendons and bodies in the robot's MJCF."""

    dead_actuators: tuple[str, ...] = ()
    locked_joints: tuple[str, ...] = ()
    cut_tendons: tuple[str, ...] = ()
    removed_bodies: tuple[str, ...] = ()


class _DisturbanceFile(FileModel):
    name: Annotated[str, StringConstraints(min_length=1, max_length=100)] | None = None
    start: _Start | None = None
    friction_scale: ScaleRange | None = None
    actuator_scale: ScaleRange | None = None
    mass_scale: ScaleRange | None = None
    control_noise: Annotated[float, Field(ge=0, le=1.0)] = 0.0
    pose_noise: _PoseNoise | None = None
    pushes: _Pushes | None = None
    world: Annotated[str, StringConstraints(min_length=1, max_length=4096)] | None = None
    damage: _Damage | None = None

    @model_validator(mode="after")
    def _ordered_ranges(self) -> _DisturbanceFile:
        for key in ("friction_scale", "actuator_scale", "mass_scale"):
            lo_hi = getattr(self, key)
            if lo_hi is not None and lo_hi[0] > lo_hi[1]:
                raise ValueError(f"{key} must be [lo, hi] with lo <= hi, got {lo_hi}")
        return self


@dataclass(frozen=True)
class Disturbance:
    """Distributions of the execution world (see the module docstring); units in the names."""

    name: str = "none"
    start_sigma_m: tuple[float, float] = (0.0, 0.0)  # x, y
    start_sigma_theta_rad: float = 0.0
    friction_scale: tuple[float, float] = (1.0, 1.0)
    actuator_scale: tuple[float, float] = (1.0, 1.0)
    mass_scale: tuple[float, float] = (1.0, 1.0)
    control_noise: float = 0.0  # σ, fraction of each actuator's control range, per step
    pose_sigma_m: float = 0.0
    pose_sigma_theta_rad: float = 0.0
    push_force_per_kg_N: float = 0.0
    push_duration_s: float = 0.0
    push_rate_hz: float = 0.0
    world: World | None = None  # None: the scenario's own
    damage: Damage | None = None
    source: str = "preset none"

    @property
    def is_nominal(self) -> bool:
        """True when every draw is the model itself (the `none` preset)."""
        return self == Disturbance(name=self.name, source=self.source)

    def to_dict(self) -> dict:
        return {
            "name": self.name,
            "start": {
                "sigma_x_m": self.start_sigma_m[0],
                "sigma_y_m": self.start_sigma_m[1],
                "sigma_theta_rad": self.start_sigma_theta_rad,
            },
            "friction_scale": list(self.friction_scale),
            "actuator_scale": list(self.actuator_scale),
            "mass_scale": list(self.mass_scale),
            "control_noise": self.control_noise,
            "pose_noise": {
                "sigma_xy_m": self.pose_sigma_m,
                "sigma_theta_rad": self.pose_sigma_theta_rad,
            },
            "pushes": {
                "force_per_kg_N": self.push_force_per_kg_N,
                "duration_s": self.push_duration_s,
                "rate_hz": self.push_rate_hz,
            },
            "world": None if self.world is None else self.world.name,
            "damage": None if self.damage is None else dataclasses.asdict(self.damage),
        }


@dataclass(frozen=True)
class DisturbanceDraw:
    """One execution world drawn from a `Disturbance`: the start pose error (x m, y m,
    θ rad), one friction factor, a factor per driven actuator and per robot body, and the
    generator that draws control noise, pose-estimate noise and pushes as the run goes."""

    disturbance: Disturbance
    index: int
    start_error: tuple[float, float, float]
    friction_scale: float
    actuator_scales: np.ndarray  # (n_actuators,) in the spec's actuator order
    mass_scales: np.ndarray  # (n_bodies,) over the model's bodies (1 for the world body)
    rng: np.random.Generator = field(repr=False, compare=False)


def load_disturbance(name_or_path: str | Path, parameter: str = "disturb") -> Disturbance:
    """A preset (`none`, `mild`, `moderate`, `severe`) or a disturbance YAML file; InputError
    naming `parameter` (the CLI's ``--disturb``) and the key."""
    text = str(name_or_path)
    if text in DISTURBANCE_PRESETS:
        preset = resources.files("gaitplan.plan").joinpath("disturbances", f"{text}.yaml")
        with resources.as_file(preset) as path:
            return _from_file(path, f"preset {text}", parameter, text)
    path = Path(text)
    if path.suffix not in (".yaml", ".yml"):
        raise InputError(
            f"{parameter}: {short(text)} is neither a preset {list(DISTURBANCE_PRESETS)} "
            "nor a .yaml file",
            parameter,
        )
    return _from_file(path, str(path), parameter, path.stem)


def _from_file(path: Path, source: str, parameter: str, default_name: str) -> Disturbance:
    try:
        raw = load_yaml(path)
        f = validate(_DisturbanceFile, raw, source, InputError)
        try:
            world = None if f.world is None else _world(f.world, path.parent)
        except InputError as exc:
            raise InputError(f"{source}: {exc}") from None
    except InputError as exc:
        raise InputError(f"{parameter}: {exc}", parameter) from None
    start, pose, pushes = f.start or _Start(), f.pose_noise or _PoseNoise(), f.pushes
    return Disturbance(
        name=f.name or default_name,
        start_sigma_m=(start.sigma_x_m, start.sigma_y_m),
        start_sigma_theta_rad=start.sigma_theta_rad,
        friction_scale=tuple(f.friction_scale or (1.0, 1.0)),
        actuator_scale=tuple(f.actuator_scale or (1.0, 1.0)),
        mass_scale=tuple(f.mass_scale or (1.0, 1.0)),
        control_noise=f.control_noise,
        pose_sigma_m=pose.sigma_xy_m,
        pose_sigma_theta_rad=pose.sigma_theta_rad,
        push_force_per_kg_N=0.0 if pushes is None else pushes.force_per_kg_N,
        push_duration_s=0.0 if pushes is None else pushes.duration_s,
        push_rate_hz=0.0 if pushes is None else pushes.rate_hz,
        world=world,
        damage=None if f.damage is None else Damage(**{k: tuple(v) for k, v in f.damage}),
        source=source,
    )


def _world(value: str, base_dir: Path) -> World:
    path = Path(value)
    if path.suffix in (".yaml", ".yml") and not path.is_absolute():
        path = base_dir / path
    try:
        return load_world(path if path.suffix in (".yaml", ".yml") else value)
    except InputError as exc:
        raise InputError(f"world: {exc}") from None


def draw_disturbance(
    disturbance: Disturbance, seed: int, index: int, n_actuators: int, n_bodies: int
) -> DisturbanceDraw:
    """Draw `index` of a run seeded by `seed`: from ``SeedSequence([seed, index])``."""
    rng = np.random.default_rng(np.random.SeedSequence([seed, index]))
    d = disturbance
    start = (
        rng.normal(0.0, d.start_sigma_m[0]),
        rng.normal(0.0, d.start_sigma_m[1]),
        rng.normal(0.0, d.start_sigma_theta_rad),
    )
    friction = rng.uniform(*d.friction_scale)
    actuators = rng.uniform(*d.actuator_scale, size=n_actuators)
    masses = rng.uniform(*d.mass_scale, size=n_bodies)
    masses[0] = 1.0  # the world body
    return DisturbanceDraw(
        d, index, tuple(float(v) for v in start), float(friction), actuators, masses, rng
    )
