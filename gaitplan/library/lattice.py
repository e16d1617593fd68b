"""A gait library as a Nav2 Smac state-lattice control set (JSON), for ROS 2 navigation stacks.

Format: the output of Nav2's lattice primitive generator, as documented in
``ros-navigation/navigation2: nav2_smac_planner/lattice_primitives/README.md`` ("Output file
structure") and read by ``nav2_smac_planner/include/nav2_smac_planner/utils.hpp``
(``fromJsonToMetaData``, ``fromJsonToMotionPrimitive``): top level ``version``,
``date_generated`` (YYYY-MM-DD), ``lattice_metadata`` {``motion_model``, ``turning_radius`` m,
``grid_resolution`` m, ``stopping_threshold``, ``num_of_headings``, ``heading_angles`` rad,
``number_of_trajectories``} and ``primitives``, each {``trajectory_id``, ``start_angle_index``,
``end_angle_index``, ``left_turn``, ``trajectory_radius`` m, ``trajectory_length`` m,
``arc_length`` m, ``straight_length`` m, ``poses``: [x m, y m, yaw rad] relative to the start
cell, yaw absolute in [0, 2π)}. What the planner relies on (``node_lattice.cpp``): the
primitives are grouped by start angle in ascending order, every heading has a group (it indexes
the groups by heading bin), the successor cell is ``node + poses[-1] / grid_resolution`` with
heading bin ``end_angle_index``, and the poses are checked for collision one by one (so they are
spaced at most one cell apart). As in the generator's files, the poses leave out the start pose
itself (the parent node's own pose); a pose list starts one step from the origin along the
start heading.

Discretisation and snapping are `export-mprim`'s (`gaitplan.library.mprim.snapped_arc`): K
uniform headings ``2πk/K``, each gait's expected transition rotated by the start heading, its end
snapped to the nearest cell and heading bin, the drift spread linearly along the constant-twist
arc. A primitive whose snapped end is its start (it moves less than half a cell and half a bin)
is left out, since it would be a self-loop; every heading must keep at least one. The lengths
are of the pose polyline from the origin; a primitive that changes heading bin is an arc of
``trajectory_radius = trajectory_length / |Δθ|`` (its mean radius of curvature), one that keeps
it straight (radius 0, ``left_turn`` true, the generator's convention). ``turning_radius`` is the
smallest arc radius (what Nav2's Dubins heuristic assumes; ``motion_model`` ``ackermann``: the
gaits' forward motions, no reversing; on a lattice coarser than a gait's reach its turn snaps to
a spin in its start cell, as the generator's ``diff`` spins, and the radius shrinks with it). A
version-4 library's short primitives follow each heading's full ones. A ``gait_bin`` and a
``duration_s`` key per primitive and a ``gaitplan`` block name the library's gaits and how long
each runs; Nav2's reader ignores keys it does not know.
"""

from __future__ import annotations

import datetime
import json
import math
from dataclasses import dataclass
from pathlib import Path

from gaitplan.errors import InputError
from gaitplan.files import write_json_atomic
from gaitplan.library.format import GaitLibrary
from gaitplan.library.mprim import check_lattice_args, snapped_arc

__all__ = [
    "DEFAULT_ANGLES",
    "DEFAULT_RESOLUTION_M",
    "LatticeFile",
    "LatticePrimitive",
    "library_lattice",
    "parse_lattice",
    "write_lattice",
]

FORMAT_VERSION = 1.0  # the generator's output version this file follows
DEFAULT_RESOLUTION_M = 0.05  # Nav2's default costmap resolution
DEFAULT_ANGLES = 16  # the generator README's recommendation
MOTION_MODEL = "ackermann"
MAX_POSES = 10_000  # per primitive: a 1 s gait at 100 m/s on a 1 cm grid
_CELL_TOLERANCE = 1e-6  # cells: how far an end pose may sit from its cell's corner


@dataclass(frozen=True)
class LatticePrimitive:
    trajectory_id: int
    start_angle_index: int
    end_angle_index: int
    left_turn: bool
    trajectory_radius_m: float
    trajectory_length_m: float
    arc_length_m: float
    straight_length_m: float
    poses: tuple[tuple[float, float, float], ...]  # (x m, y m, yaw rad), the start pose left out
    gait_bin: int | None = None
    duration_s: float | None = None  # how long the gait runs (a short primitive or the library's)

    def to_dict(self) -> dict:
        d = {
            "trajectory_id": self.trajectory_id,
            "start_angle_index": self.start_angle_index,
            "end_angle_index": self.end_angle_index,
            "left_turn": self.left_turn,
            "trajectory_radius": self.trajectory_radius_m,
            "trajectory_length": self.trajectory_length_m,
            "arc_length": self.arc_length_m,
            "straight_length": self.straight_length_m,
            "poses": [list(p) for p in self.poses],
        }
        if self.gait_bin is not None:
            d["gait_bin"] = self.gait_bin
        if self.duration_s is not None:
            d["duration_s"] = self.duration_s
        return d


@dataclass(frozen=True)
class LatticeFile:
    resolution_m: float
    n_angles: int
    turning_radius_m: float
    primitives: tuple[LatticePrimitive, ...]
    date_generated: str  # YYYY-MM-DD
    motion_model: str = MOTION_MODEL
    n_dropped: int = 0  # (gait, start angle) pairs left out: their snapped end is their start
    gaitplan: dict | None = None  # which library the primitives came from

    @property
    def heading_angles_rad(self) -> list[float]:
        return [2 * math.pi * k / self.n_angles for k in range(self.n_angles)]

    def to_dict(self) -> dict:
        d = {
            "version": FORMAT_VERSION,
            "date_generated": self.date_generated,
            "lattice_metadata": {
                "motion_model": self.motion_model,
                "turning_radius": self.turning_radius_m,
                "grid_resolution": self.resolution_m,
                "stopping_threshold": 0,  # the generator's search setting; no search made these
                "num_of_headings": self.n_angles,
                "heading_angles": self.heading_angles_rad,
                "number_of_trajectories": len(self.primitives),
            },
            "primitives": [p.to_dict() for p in self.primitives],
        }
        return d if self.gaitplan is None else d | {"gaitplan": self.gaitplan}


def _n_poses(transition, resolution_m: float, n_angles: int) -> int:
    """Poses (with the start) so that neighbours lie within a cell and half a heading bin."""
    t = transition
    half = t.dtheta_rad / 2
    scale = half / math.tan(half) if abs(half) > 1e-9 else 1.0
    arc_m = math.hypot(scale * t.dx_m + half * t.dy_m, -half * t.dx_m + scale * t.dy_m)
    reach_m = arc_m + resolution_m  # the constant-twist arc's length + the snap's drift
    turn_bins = abs(t.dtheta_rad) / (2 * math.pi / n_angles) + 0.5
    return min(
        MAX_POSES, max(2, math.ceil(reach_m / resolution_m) + 1, math.ceil(2 * turn_bins) + 1)
    )


def _primitive(
    trajectory_id: int,
    k: int,
    end: tuple[int, int, int],
    n_angles: int,
    poses,
    gait_bin: int,
    duration_s: float,
) -> LatticePrimitive:
    xy = [(0.0, 0.0)] + [(x, y) for x, y, _ in poses]
    length_m = sum(math.dist(a, b) for a, b in zip(xy, xy[1:]))
    turn_rad = (end[2] - k) * 2 * math.pi / n_angles
    turning = end[2] % n_angles != k
    return LatticePrimitive(
        trajectory_id=trajectory_id,
        start_angle_index=k,
        end_angle_index=end[2] % n_angles,
        left_turn=turn_rad > 0 or not turning,
        trajectory_radius_m=length_m / abs(turn_rad) if turning else 0.0,
        trajectory_length_m=length_m,
        arc_length_m=length_m if turning else 0.0,
        straight_length_m=0.0 if turning else length_m,
        poses=tuple(poses),
        gait_bin=gait_bin,
        duration_s=duration_s,
    )


def library_lattice(
    library: GaitLibrary,
    resolution_m: float = DEFAULT_RESOLUTION_M,
    n_angles: int = DEFAULT_ANGLES,
    *,
    date: datetime.date | None = None,
) -> LatticeFile:
    """Every gait from every start heading (see the module docstring); `resolution_m` > 0,
    1 ≤ `n_angles` ≤ 360; `date` (default: today, UTC) is written as ``date_generated``."""
    check_lattice_args(library, resolution_m, n_angles)
    primitives: list[LatticePrimitive] = []
    dropped = 0
    for k in range(n_angles):
        kept = 0
        for gait, transition in library.primitives():
            n = _n_poses(transition, resolution_m, n_angles)
            poses, end = snapped_arc(transition, k, n_angles, resolution_m, n)
            if end[:2] == (0, 0) and end[2] % n_angles == k:
                dropped += 1
                continue
            yaw = (end[2] % n_angles) * 2 * math.pi / n_angles  # heading_angles[end bin]
            exact_end = (end[0] * resolution_m, end[1] * resolution_m, yaw)
            poses = poses[1:-1] + (exact_end,)
            primitives.append(
                _primitive(
                    len(primitives), k, end, n_angles, poses, gait.bin, transition.duration_s
                )
            )
            kept += 1
        if kept == 0:
            raise InputError(
                f"--resolution {resolution_m:g} / --angles {n_angles}: every gait from heading "
                f"{k} ends in its start cell and heading bin; use a finer lattice"
            )
    radii = [p.trajectory_radius_m for p in primitives if p.trajectory_radius_m > 0]
    if not radii:
        raise InputError(
            f"--angles {n_angles}: no gait turns by half a heading bin; Nav2 needs a turning "
            "radius (use more --angles)"
        )
    day = date or datetime.datetime.now(datetime.UTC).date()
    provenance = {
        "robot": library.robot,
        "method": library.provenance.method,
        "primitive_duration_s": library.primitive_duration_s,
        "n_gaits": len(library.gaits),
        "n_dropped": dropped,
    }
    return LatticeFile(
        resolution_m, n_angles, min(radii), tuple(primitives), day.isoformat(),
        n_dropped=dropped, gaitplan=provenance,
    )  # fmt: skip


def write_lattice(
    library: GaitLibrary, resolution_m: float, n_angles: int, path: str | Path
) -> LatticeFile:
    """Export `library` to `path` (written atomically); returns what was written."""
    lattice = library_lattice(library, resolution_m, n_angles)
    write_json_atomic(path, lattice.to_dict())
    return lattice


def _get(d: dict, key: str, kind: type | tuple[type, ...], where: str):
    if not isinstance(d, dict) or key not in d:
        raise ValueError(f"{where}: missing {key!r}")
    value = d[key]
    if isinstance(value, bool) and kind is not bool:
        raise ValueError(f"{where}.{key}: expected {kind}, got a boolean")
    if not isinstance(value, kind):
        raise ValueError(f"{where}.{key}: expected {kind}, got {type(value).__name__}")
    return value


def parse_lattice(text: str) -> LatticeFile:
    """Read a control set back, checking what Nav2's reader and planner rely on: every field
    present with its type, ``number_of_trajectories`` and ``num_of_headings`` consistent, groups
    by ascending start angle covering every heading, each last pose on a cell corner with the
    yaw of its ``end_angle_index``. ValueError naming the trajectory otherwise."""
    d = json.loads(text)
    _get(d, "version", (int, float), "file")
    _get(d, "date_generated", str, "file")
    datetime.date.fromisoformat(d["date_generated"])
    meta = _get(d, "lattice_metadata", dict, "file")
    resolution = float(_get(meta, "grid_resolution", (int, float), "lattice_metadata"))
    n_angles = _get(meta, "num_of_headings", int, "lattice_metadata")
    angles = _get(meta, "heading_angles", list, "lattice_metadata")
    if len(angles) != n_angles:
        raise ValueError(f"heading_angles: {len(angles)} angles for num_of_headings {n_angles}")
    for key in ("turning_radius", "stopping_threshold"):
        _get(meta, key, (int, float), "lattice_metadata")
    motion_model = _get(meta, "motion_model", str, "lattice_metadata")
    raw = _get(d, "primitives", list, "file")
    if _get(meta, "number_of_trajectories", int, "lattice_metadata") != len(raw):
        raise ValueError(f"number_of_trajectories {meta['number_of_trajectories']} != {len(raw)}")
    primitives = []
    for i, p in enumerate(raw):
        where = f"primitives[{i}]"
        ints = [_get(p, k, int, where) for k in ("trajectory_id", "start_angle_index")]
        end_k = _get(p, "end_angle_index", int, where)
        floats = [
            float(_get(p, k, (int, float), where))
            for k in ("trajectory_radius", "trajectory_length", "arc_length", "straight_length")
        ]
        poses = tuple(tuple(float(v) for v in pose) for pose in _get(p, "poses", list, where))
        if not poses or any(len(pose) != 3 for pose in poses):
            raise ValueError(f"{where}.poses: expected a non-empty list of [x, y, yaw]")
        prim = LatticePrimitive(
            *ints,
            end_k,
            _get(p, "left_turn", bool, where),
            *floats,
            poses,
            p.get("gait_bin"),
            p.get("duration_s"),
        )
        _check_end(prim, resolution, angles, where)
        primitives.append(prim)
    starts = [p.start_angle_index for p in primitives]
    if starts != sorted(starts) or sorted(set(starts)) != list(range(n_angles)):
        raise ValueError("primitives: start_angle_index must run through every heading in order")
    return LatticeFile(
        resolution, n_angles, float(meta["turning_radius"]), tuple(primitives),
        d["date_generated"], motion_model, gaitplan=d.get("gaitplan"),
    )  # fmt: skip


def _check_end(p: LatticePrimitive, resolution_m: float, angles: list, where: str) -> None:
    if not (0 <= p.start_angle_index < len(angles) and 0 <= p.end_angle_index < len(angles)):
        raise ValueError(f"{where} (trajectory {p.trajectory_id}): angle index out of range")
    x, y, yaw = p.poses[-1]
    for value, axis in ((x, "x"), (y, "y")):
        cells = value / resolution_m
        if abs(cells - round(cells)) > _CELL_TOLERANCE:
            raise ValueError(
                f"{where} (trajectory {p.trajectory_id}): last pose {axis} = {value} m is not "
                f"on the {resolution_m} m grid"
            )
    off = (yaw - angles[p.end_angle_index] + math.pi) % (2 * math.pi) - math.pi
    if abs(off) > 1e-6:
        raise ValueError(
            f"{where} (trajectory {p.trajectory_id}): last yaw {yaw} is not heading_angles"
            f"[{p.end_angle_index}]"
        )
