"""Worlds: gravity, ground friction and rough terrain, applied to any robot's MJCF through MjSpec.

A world is a preset name (`earth`, `moon`, `mars`) or a YAML file::

    gravity: moon            # a preset, or the magnitude in m/s² (>= 0)
    friction: {sliding: 0.8, torsional: 0.005, rolling: 0.0001}   # optional, the floor's
    terrain: {amplitude_m: 0.05, wavelength_m: 1.0, seed: 0}      # optional heightfield

`earth` with no friction and no terrain leaves the robot's MJCF untouched (same model hash). A
given friction becomes the floor's and wins every contact with it (the floor geom gets priority
1; MuJoCo otherwise takes the larger friction of the two geoms). Terrain is band-limited noise
(white noise filtered in the Fourier domain to a Gaussian band around `wavelength_m`, numpy
only), scaled so its highest point is `amplitude_m` above and its lowest `amplitude_m` below z =
0, over a square of `size_m`, replacing the robot file's plane `floor` geom.
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Annotated

import mujoco
import numpy as np
from pydantic import Field, field_validator

from gaitplan.errors import InputError
from gaitplan.files import load_yaml
from gaitplan.mujoco_log import quiet_mujoco
from gaitplan.validation import FileModel, validate

__all__ = [
    "EARTH",
    "GRAVITY_PRESETS_M_S2",
    "Friction",
    "Terrain",
    "World",
    "compile_mjcf",
    "load_world",
    "resolve_world",
    "world_from_dict",
    "world_from_record",
]

quiet_mujoco()  # every process that compiles a model: no WARNING lines, no MUJOCO_LOG.TXT

GRAVITY_PRESETS_M_S2 = {"earth": 9.81, "moon": 1.62, "mars": 3.71}
FLOOR_GEOM = "floor"  # every robot file names its ground plane so


@dataclass(frozen=True)
class Friction:
    """The floor's MuJoCo friction coefficients (sliding, torsional m, rolling m)."""

    sliding: float
    torsional: float = 0.005
    rolling: float = 0.0001


@dataclass(frozen=True)
class Terrain:
    """Seeded rough ground: heights within ±`amplitude_m`, features about `wavelength_m` apart."""

    amplitude_m: float
    wavelength_m: float
    seed: int = 0
    size_m: float = 40.0
    resolution_m: float = 0.05

    def heights_m(self) -> np.ndarray:
        """Height grid, shape ``(n, n)``, row i at y = -size/2 + i·size/(n-1) (MuJoCo's layout)."""
        n = int(round(self.size_m / self.resolution_m)) + 1
        rng = np.random.default_rng(self.seed)
        white = rng.standard_normal((n, n))
        k = np.fft.fftfreq(n, d=self.resolution_m)  # cycles per metre
        kx, ky = np.meshgrid(k, k)
        k_radial = np.hypot(kx, ky)
        k0 = 1.0 / self.wavelength_m
        band = np.exp(-0.5 * ((k_radial - k0) / (0.5 * k0)) ** 2)
        heights = np.real(np.fft.ifft2(np.fft.fft2(white) * band))
        peak = np.abs(heights).max()
        return heights / peak * self.amplitude_m if peak > 0 else heights

    def height_at_m(self, x: float, y: float) -> float:
        """Bilinear height of the grid at (x, y); 0 outside it."""
        heights = self._cached_heights()
        n = heights.shape[0]
        u = (x + self.size_m / 2) / self.resolution_m
        v = (y + self.size_m / 2) / self.resolution_m
        if not (0 <= u <= n - 1 and 0 <= v <= n - 1):
            return 0.0
        j, i = min(int(u), n - 2), min(int(v), n - 2)
        fu, fv = u - j, v - i
        top = heights[i, j] * (1 - fu) + heights[i, j + 1] * fu
        bottom = heights[i + 1, j] * (1 - fu) + heights[i + 1, j + 1] * fu
        return float(top * (1 - fv) + bottom * fv)

    def height_range_in_disc_m(self, x: float, y: float, radius_m: float) -> tuple[float, float]:
        """(lowest, highest) grid height within `radius_m` of (x, y), m; (0, 0) off the grid."""
        heights = self._cached_heights()
        n = heights.shape[0]
        r = self.resolution_m
        lo_j = max(0, int(np.floor((x - radius_m + self.size_m / 2) / r)))
        hi_j = min(n - 1, int(np.ceil((x + radius_m + self.size_m / 2) / r)))
        lo_i = max(0, int(np.floor((y - radius_m + self.size_m / 2) / r)))
        hi_i = min(n - 1, int(np.ceil((y + radius_m + self.size_m / 2) / r)))
        if lo_j > hi_j or lo_i > hi_i:
            return 0.0, 0.0
        patch = heights[lo_i : hi_i + 1, lo_j : hi_j + 1]
        return float(patch.min()), float(patch.max())

    def _cached_heights(self) -> np.ndarray:
        cached = _HEIGHTS.get(self)
        if cached is None:
            cached = _HEIGHTS[self] = self.heights_m()
        return cached


_HEIGHTS: dict[Terrain, np.ndarray] = {}


@dataclass(frozen=True)
class World:
    """Where a robot is simulated: gravity magnitude (m/s², down), floor friction, terrain."""

    name: str = "earth"
    gravity_m_s2: float = GRAVITY_PRESETS_M_S2["earth"]
    friction: Friction | None = None
    terrain: Terrain | None = None
    source: str = field(default="preset", compare=False)

    @property
    def is_default(self) -> bool:
        """Earth, the robot file's own friction, flat: the MJCF is used as written."""
        return (
            self.gravity_m_s2 == GRAVITY_PRESETS_M_S2["earth"]
            and self.friction is None
            and self.terrain is None
        )

    def to_dict(self) -> dict:
        return {
            "name": self.name,
            "gravity_m_s2": self.gravity_m_s2,
            "friction": None if self.friction is None else asdict(self.friction),
            "terrain": None if self.terrain is None else asdict(self.terrain),
        }

    def world_hash(self) -> str:
        """16 hex digits over the physical content (not the name): equal worlds, equal hashes."""
        content = {k: v for k, v in self.to_dict().items() if k != "name"}
        return hashlib.sha256(json.dumps(content, sort_keys=True).encode()).hexdigest()[:16]

    def height_at_m(self, x: float, y: float) -> float:
        """Ground height at (x, y) in metres (0 on flat ground)."""
        return 0.0 if self.terrain is None else self.terrain.height_at_m(x, y)

    def height_range_in_disc_m(self, x: float, y: float, radius_m: float) -> tuple[float, float]:
        """(lowest, highest) ground height within `radius_m` of (x, y), m; (0, 0) when flat."""
        if self.terrain is None:
            return 0.0, 0.0
        return self.terrain.height_range_in_disc_m(x, y, radius_m)

    def record(self) -> dict:
        """JSON-ready description plus its hash (what a library or run stores)."""
        return {**self.to_dict(), "world_hash": self.world_hash()}

    def apply(self, spec: mujoco.MjSpec) -> None:
        """Edit a robot's MjSpec in place: gravity, floor friction, floor → heightfield."""
        if self.is_default:
            return
        spec.option.gravity = [0.0, 0.0, -self.gravity_m_s2]
        if self.friction is None and self.terrain is None:
            return  # gravity alone: no floor to edit
        floor = spec.geom(FLOOR_GEOM)
        if floor is None:
            raise InputError(
                f"world {self.name}: the robot's MJCF has no geom named {FLOOR_GEOM!r}"
            )
        if self.friction is not None:
            floor.friction = [self.friction.sliding, self.friction.torsional, self.friction.rolling]
            floor.priority = 1
        if self.terrain is not None:
            t = self.terrain
            heights = t.heights_m()
            n = heights.shape[0]
            elevation_m = 2 * t.amplitude_m if t.amplitude_m > 0 else 1e-6
            normalized = (heights + t.amplitude_m) / elevation_m
            spec.add_hfield(
                name="terrain",
                size=[t.size_m / 2, t.size_m / 2, elevation_m, 0.1],
                nrow=n,
                ncol=n,
                userdata=normalized.ravel().tolist(),
            )
            floor.type = mujoco.mjtGeom.mjGEOM_HFIELD
            floor.hfieldname = "terrain"
            floor.pos = [0.0, 0.0, -t.amplitude_m]


EARTH = World()


def compile_mjcf(mjcf_text: str, world: World | None = None) -> mujoco.MjModel:
    """Compile an MJCF string in `world` (None or the default world: exactly as written)."""
    if world is None or world.is_default:
        return mujoco.MjModel.from_xml_string(mjcf_text)
    spec = mujoco.MjSpec.from_string(mjcf_text)
    world.apply(spec)
    return spec.compile()


# ---------------------------------------------------------------- reading


NonNegative = Annotated[float, Field(ge=0, le=1e3)]
MAX_GRAVITY_M_S2 = 1e3


class _FrictionFile(FileModel):
    sliding: NonNegative
    torsional: NonNegative = 0.005
    rolling: NonNegative = 0.0001


class _TerrainFile(FileModel):
    amplitude_m: Annotated[float, Field(ge=0, le=10)]
    wavelength_m: Annotated[float, Field(gt=0, le=1e3)]
    seed: Annotated[int, Field(ge=0, lt=2**63)] = 0
    size_m: Annotated[float, Field(gt=0, le=1e3)] = 40.0
    resolution_m: Annotated[float, Field(ge=0.01, le=10)] = 0.05


class _WorldFile(FileModel):
    name: Annotated[str, Field(min_length=1, max_length=100)] | None = None
    gravity: str | float = "earth"
    friction: _FrictionFile | None = None
    terrain: _TerrainFile | None = None

    @field_validator("gravity", mode="before")
    @classmethod
    def _gravity(cls, value: object) -> str | float:
        if isinstance(value, str) and value in GRAVITY_PRESETS_M_S2:
            return value
        number = isinstance(value, (int, float)) and not isinstance(value, bool)
        if number and math.isfinite(value) and 0 <= value <= MAX_GRAVITY_M_S2:
            return float(value)
        raise ValueError(
            f"must be earth, moon, mars or a magnitude in [0, {MAX_GRAVITY_M_S2:g}] m/s², "
            f"got {value!r}"
        )


def load_world(name_or_path: str | Path) -> World:
    """A preset (`earth`, `moon`, `mars`) or a world YAML file; InputError naming the key."""
    text = str(name_or_path)
    if text in GRAVITY_PRESETS_M_S2:
        return World(name=text, gravity_m_s2=GRAVITY_PRESETS_M_S2[text])
    path = Path(text)
    if path.suffix not in (".yaml", ".yml"):
        raise InputError(
            f"world {text!r} is neither a preset {sorted(GRAVITY_PRESETS_M_S2)} nor a .yaml file"
        )
    return world_from_dict(load_yaml(path), str(path))


def resolve_world(world: str | Path | World | None, parameter: str = "world") -> World:
    """A World as given, a preset or a world file by name, or Earth for None; InputError naming
    `parameter` (the CLI shows it as ``--world``)."""
    if world is None:
        return EARTH
    if isinstance(world, World):
        return world
    try:
        return load_world(world)
    except InputError as exc:
        raise InputError(f"{parameter}: {exc}", parameter) from None


def world_from_dict(raw: object, source: str = "<world>") -> World:
    """Validate a parsed world description."""
    f = validate(_WorldFile, raw, source, InputError)
    gravity = GRAVITY_PRESETS_M_S2[f.gravity] if isinstance(f.gravity, str) else f.gravity
    if f.terrain is not None and f.terrain.wavelength_m < 2 * f.terrain.resolution_m:
        raise InputError(
            f"{source}: terrain.wavelength_m must be at least twice terrain.resolution_m "
            f"({2 * f.terrain.resolution_m:g} m), got {f.terrain.wavelength_m:g}"
        )
    if f.terrain is not None and (f.terrain.size_m / f.terrain.resolution_m) > 4000:
        raise InputError(f"{source}: terrain.size_m / terrain.resolution_m must be <= 4000 cells")
    return World(
        name=f.name or Path(source).stem,
        gravity_m_s2=float(gravity),
        friction=None if f.friction is None else Friction(**f.friction.model_dump()),
        terrain=None if f.terrain is None else Terrain(**f.terrain.model_dump()),
        source=source,
    )


def world_from_record(record: dict, source: str = "world") -> World:
    """The world a `World.record()` describes (a library's or a run's); InputError if malformed
    or if its stored hash does not match its content."""
    if not isinstance(record, dict):
        raise InputError(
            f"{source}: expected a world record (a mapping), got {type(record).__name__}"
        )
    unknown = sorted(set(record) - {"name", "gravity_m_s2", "friction", "terrain", "world_hash"})
    if unknown:
        raise InputError(f"{source}: unknown key {unknown[0]!r} in a world record")
    raw = {
        "name": record.get("name"),
        "gravity": record.get("gravity_m_s2"),
        "friction": record.get("friction"),
        "terrain": record.get("terrain"),
    }
    world = world_from_dict({k: v for k, v in raw.items() if v is not None}, source)
    stored = record.get("world_hash")
    if stored is not None and stored != world.world_hash():
        raise InputError(
            f"{source}: world_hash {stored} does not match its description ({world.world_hash()})"
        )
    return world
