"""Robot specification records: what a robot is, besides its MJCF."""

from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass, fields
from enum import Enum, StrEnum
from importlib import resources
from pathlib import Path

import mujoco
import numpy as np

from gaitplan.errors import InputError
from gaitplan.robots.edits import edited_mjcf, load_mjspec, model_files
from gaitplan.robots.network import ModelEdits, NetworkSpec
from gaitplan.worlds import World, compile_mjcf

SAMPLE_STRIDE_STEPS = 4  # rollouts sample every this many steps: durations are multiples of it


@dataclass(frozen=True)
class ParamSpec:
    """One free CPG parameter: name, unit, box bounds, default and what it does."""

    name: str
    unit: str
    low: float
    high: float
    default: float
    doc: str


@dataclass(frozen=True)
class StabilitySpec:
    """When a measured gait counts as stable (thesis §4.3)."""

    min_forward_velocity_m_s: float
    max_yaw_rate_deviation_deg_s: float
    min_up_z: float  # cosine of the largest tilt of the reference body before it counts as tipped


class HeadingKind(StrEnum):
    """How a robot's heading is read from a state (`Trace.heading_rad`)."""

    BODY_AXES = "body-axes"  # direction of the summed x axes of the reference bodies
    # direction of the reference point's displacement over a centred `heading_window_s` window
    # (a rolling robot has no body axis that stays forward)
    TRAVEL_DIRECTION = "travel-direction"


@dataclass(frozen=True)
class RobotSpec:
    """A registered robot: its MJCF (package data), CPG kind, parameters, bins and thresholds.

    `yaw_rate_bin_edges_deg_s` has N + 1 increasing edges; bin k holds stable gaits with
    edges[k] <= yaw rate < edges[k+1]. With `speed_bin_edges_m_s` (M + 1 increasing edges) the
    behaviour space is 2-D: cell k = i·M + j holds the gaits of yaw-rate bin i whose forward
    speed lies in speed bin j (`bin_of`), so a library keeps slow, tight turns beside fast gaits
    at the same yaw rate; n_bins is then N·M.

    Evaluation settings with defaults: `rest_settle_s` (how long the cached rest state settles),
    `heading_kind` and `heading_window_s` (the travel-direction window, required for that kind),
    `n_starts` (starts per evaluation for robust scoring).
    """

    name: str
    description: str
    mjcf_file: str
    cpg: str
    actuators: tuple[str, ...]
    reference_bodies: tuple[str, ...]
    reference_point: str
    heading: str
    params: tuple[ParamSpec, ...]
    yaw_rate_bin_edges_deg_s: tuple[float, ...]
    stability: StabilitySpec
    settle_duration_s: float
    measure_duration_s: float
    primitive_duration_s: float
    footprint_radius_m: float
    rest_settle_s: float = 1.0
    heading_kind: HeadingKind = HeadingKind.BODY_AXES
    heading_window_s: float | None = None
    n_starts: int = 1
    # where the MJCF lives: a resource of this package, or (None) `mjcf_file` is a file path
    mjcf_package: str | None = "gaitplan.robots"
    cpg_network: NetworkSpec | None = None  # the phase-oscillator-network kind's description
    model_edits: ModelEdits | None = None  # MjSpec edits stated in the robot file
    source: str = "built-in"  # built-in, file or plugin (what `gaitplan robots` shows)
    definition_file: str | None = None  # the robot file this spec was read from
    # durations (s, each shorter than `primitive_duration_s`) a library's short primitives are
    # measured for by default (`gaitplan library add-short-primitives`); planning only, so it
    # is not part of the model hash
    short_primitive_durations_s: tuple[float, ...] = ()
    # a second behaviour axis: forward-speed bin edges (m/s); () = yaw-rate bins only
    speed_bin_edges_m_s: tuple[float, ...] = ()

    def __post_init__(self) -> None:
        object.__setattr__(self, "heading_kind", HeadingKind(self.heading_kind))
        if self.heading_kind is HeadingKind.TRAVEL_DIRECTION and not (
            self.heading_window_s is not None and self.heading_window_s > 0
        ):
            raise InputError(
                f"robot {self.name}: heading_kind travel-direction needs heading_window_s > 0, "
                f"got {self.heading_window_s!r}"
            )
        if self.n_starts < 1:
            raise InputError(f"robot {self.name}: n_starts must be >= 1, got {self.n_starts}")

    @property
    def reference(self) -> str:
        """What another process passes to `get_robot` for this robot: the name of a built-in or
        plugin robot, the robot file's absolute path otherwise."""
        return self.definition_file if self.source == "file" else self.name

    @property
    def param_names(self) -> tuple[str, ...]:
        return tuple(p.name for p in self.params)

    @property
    def n_params(self) -> int:
        return len(self.params)

    @property
    def n_yaw_bins(self) -> int:
        return len(self.yaw_rate_bin_edges_deg_s) - 1

    @property
    def n_speed_bins(self) -> int:
        """Speed bins per yaw-rate bin (1 without `speed_bin_edges_m_s`)."""
        return max(1, len(self.speed_bin_edges_m_s) - 1)

    @property
    def n_bins(self) -> int:
        """Cells of the behaviour space: yaw-rate bins × speed bins."""
        return self.n_yaw_bins * self.n_speed_bins

    @property
    def lower_bounds(self) -> np.ndarray:
        return np.array([p.low for p in self.params])

    @property
    def upper_bounds(self) -> np.ndarray:
        return np.array([p.high for p in self.params])

    @property
    def default_params(self) -> np.ndarray:
        return np.array([p.default for p in self.params])

    def mjcf_path(self) -> Path:
        """The MJCF file as given (before the model edits)."""
        if self.mjcf_package is None:
            return Path(self.mjcf_file)
        return Path(str(resources.files(self.mjcf_package).joinpath(self.mjcf_file)))

    def source_mjcf_text(self) -> str:
        """The MJCF file's text, unedited."""
        return self.mjcf_path().read_text()

    def mjcf_text(self) -> str:
        """The robot's MJCF: the file itself, or MjSpec's XML of it after the model edits (or,
        for a file that includes others or reads asset files, with its includes inlined and
        asset paths absolute), which compiles from any working directory."""
        source = self.definition_file or self.name
        if self.model_edits is None:
            if not model_files(self.mjcf_path(), source):
                return self.source_mjcf_text()
            return load_mjspec(self.mjcf_path(), source).to_xml()
        return edited_mjcf(
            self.mjcf_path(), self.model_edits, self.actuators, self.reference_bodies, source
        )

    def load_model(self, world: World | None = None) -> mujoco.MjModel:
        """The robot's MuJoCo model in `world` (None: Earth, flat, the file's own friction)."""
        return compile_mjcf(self.mjcf_text(), world)

    def model_hash(self) -> str:
        """sha256 over the MJCF file's text, every file it reads (includes, meshes, textures,
        heightfields, skins: path relative to the MJCF and content) and everything in the spec
        that changes an outcome (for a robot file: every key but name-independent
        documentation, model edits included)."""
        h = hashlib.sha256(self.source_mjcf_text().encode())
        base = self.mjcf_path().parent.resolve()
        for file in model_files(self.mjcf_path(), self.definition_file or self.name):
            name = file.relative_to(base) if file.is_relative_to(base) else file
            h.update(f"\0{name}\0".encode() + file.read_bytes())
        h.update(repr(self._outcome_fields()).encode())
        return h.hexdigest()[:16]

    def _outcome_fields(self) -> tuple:
        # the built-in robots' hashes predate the robot files (their shipped libraries store
        # them), so the fields added with the files join only for the other robots
        added = ()
        if self.source != "built-in" or self.cpg_network or self.model_edits:
            added = (self.actuators, self.reference_bodies, self.cpg_network, self.model_edits)
        return (
            (
                self.name,
                self.cpg,
                self.params,
                self.yaw_rate_bin_edges_deg_s,
                self.stability,
                self.settle_duration_s,
                self.measure_duration_s,
                self.primitive_duration_s,
                self._evaluation_settings(),
            )
            + added
            + ((self.speed_bin_edges_m_s,) if self.speed_bin_edges_m_s else ())
        )

    def _evaluation_settings(self) -> list[tuple[str, object]]:
        """The evaluation settings that differ from their defaults, sorted by name.

        Robots once kept these in an untyped `extra` dict holding only the non-default ones; the
        hash keeps that form so model hashes (and the libraries that store them) stay valid.
        """
        settings = []
        for f in sorted(fields(self), key=lambda f: f.name):
            if f.name in _EVALUATION_SETTINGS and getattr(self, f.name) != f.default:
                value = getattr(self, f.name)
                settings.append((f.name, value.value if isinstance(value, Enum) else value))
        return settings

    def bin_of(
        self, yaw_rate_deg_s: float, forward_velocity_m_s: float | None = None
    ) -> int | None:
        """Index of the behaviour cell holding this yaw rate (and, in a 2-D space, forward
        speed, which it then needs), or None outside all cells."""
        i = _interval(self.yaw_rate_bin_edges_deg_s, yaw_rate_deg_s)
        if not self.speed_bin_edges_m_s or i is None:
            return i
        if forward_velocity_m_s is None:
            raise ValueError(f"robot {self.name}: a 2-D behaviour cell needs the forward speed")
        j = _interval(self.speed_bin_edges_m_s, forward_velocity_m_s)
        return None if j is None else i * self.n_speed_bins + j

    def bin_ranges(self, k: int) -> tuple[tuple[float, float], tuple[float, float] | None]:
        """Cell `k`'s yaw-rate range (deg/s) and speed range (m/s; None in a 1-D space)."""
        return cell_ranges(self.yaw_rate_bin_edges_deg_s, self.speed_bin_edges_m_s, k)

    def bin_label(self, k: int) -> str:
        """Cell `k` in words: ``[-6, 6) deg/s`` or ``[-6, 6) deg/s × [0.3, 0.6) m/s``."""
        return cell_label(self.yaw_rate_bin_edges_deg_s, self.speed_bin_edges_m_s, k)

    def params_from_mapping(self, values: dict[str, float], source: str = "--params") -> np.ndarray:
        """Full parameter vector from name -> value overrides; unnamed ones take the defaults."""
        vector = self.default_params
        index = {name: i for i, name in enumerate(self.param_names)}
        for name, value in values.items():
            if name not in index:
                raise InputError(
                    f"{source}: unknown parameter {name!r} for robot {self.name}; "
                    f"expected one of {', '.join(self.param_names)}"
                )
            vector[index[name]] = value
        self.check_params(vector, source)
        return vector

    def check_params(self, vector: np.ndarray, source: str = "params") -> None:
        """Raise InputError unless `vector` is finite, of the right length and inside the bounds."""
        vector = np.asarray(vector, dtype=float)
        if vector.shape != (self.n_params,):
            raise InputError(
                f"{source}: expected {self.n_params} parameters for {self.name}, got shape {vector.shape}"
            )
        for p, v in zip(self.params, vector):
            if not math.isfinite(v):
                raise InputError(f"{source}: parameter {p.name} must be a finite number, got {v}")
            if not p.low <= v <= p.high:
                raise InputError(
                    f"{source}: parameter {p.name} = {v:g} is outside its bounds "
                    f"[{p.low:g}, {p.high:g}] {p.unit}"
                )

    def to_dict(self) -> dict:
        """Everything a user needs to know about the robot, JSON-ready."""
        return {
            "name": self.name,
            "description": self.description,
            "source": self.source,
            "definition_file": self.definition_file,
            "cpg": self.cpg,
            "actuators": list(self.actuators),
            "reference_point": self.reference_point,
            "heading": self.heading,
            "params": [
                {
                    "name": p.name,
                    "unit": p.unit,
                    "low": p.low,
                    "high": p.high,
                    "default": p.default,
                    "doc": p.doc,
                }
                for p in self.params
            ],
            "yaw_rate_bin_edges_deg_s": list(self.yaw_rate_bin_edges_deg_s),
            **(
                {"speed_bin_edges_m_s": list(self.speed_bin_edges_m_s)}
                if self.speed_bin_edges_m_s
                else {}
            ),
            "n_bins": self.n_bins,
            "stability": {
                "min_forward_velocity_m_s": self.stability.min_forward_velocity_m_s,
                "max_yaw_rate_deviation_deg_s": self.stability.max_yaw_rate_deviation_deg_s,
                "min_up_z": self.stability.min_up_z,
            },
            "settle_duration_s": self.settle_duration_s,
            "measure_duration_s": self.measure_duration_s,
            "primitive_duration_s": self.primitive_duration_s,
            "short_primitive_durations_s": list(self.short_primitive_durations_s),
            "footprint_radius_m": self.footprint_radius_m,
            "model_hash": self.model_hash(),
        }


def whole_samples(duration_s: float, sample_s: float) -> bool:
    """Whether `duration_s` is a whole number of the rollouts' samples of `sample_s`."""
    samples = duration_s / sample_s
    return abs(samples - round(samples)) <= 1e-6 * max(1.0, samples)


def cell_ranges(
    yaw_edges_deg_s: tuple[float, ...], speed_edges_m_s: tuple[float, ...], k: int
) -> tuple[tuple[float, float], tuple[float, float] | None]:
    """Behaviour cell `k`'s yaw-rate range (deg/s) and speed range (m/s; None without speed
    edges): cell i·M + j is yaw-rate bin i, speed bin j."""
    if not speed_edges_m_s:
        return (yaw_edges_deg_s[k], yaw_edges_deg_s[k + 1]), None
    i, j = divmod(k, len(speed_edges_m_s) - 1)
    return (
        (yaw_edges_deg_s[i], yaw_edges_deg_s[i + 1]),
        (speed_edges_m_s[j], speed_edges_m_s[j + 1]),
    )


def cell_label(
    yaw_edges_deg_s: tuple[float, ...], speed_edges_m_s: tuple[float, ...], k: int
) -> str:
    """Cell `k` in words: ``[-6, 6) deg/s`` or ``[-6, 6) deg/s × [0.3, 0.6) m/s``."""
    (a, b), speed = cell_ranges(yaw_edges_deg_s, speed_edges_m_s, k)
    label = f"[{a:g}, {b:g}) deg/s"
    return label if speed is None else f"{label} × [{speed[0]:g}, {speed[1]:g}) m/s"


def _interval(edges: tuple[float, ...], value: float) -> int | None:
    """Index k with edges[k] <= value < edges[k+1], or None (outside, or not finite)."""
    if not math.isfinite(value) or not edges[0] <= value < edges[-1]:
        return None
    return int(np.searchsorted(edges, value, side="right") - 1)


_EVALUATION_SETTINGS = ("heading_kind", "heading_window_s", "n_starts", "rest_settle_s")
