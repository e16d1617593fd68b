"""Gait-library file: JSON, `schema_version` 1 to 4, validated on load, written atomically.

A library holds at most one gait per behaviour cell of its robot (a yaw-rate bin, or in a 2-D
space a yaw-rate bin × forward-speed bin, `RobotSpec.bin_of`), each with its CPG parameters,
measured steady-state motion and expected SE(2) transition per primitive. Version 2 adds the
`switch` table: the expected transition of gait j's first primitive right after gait i ran at
steady state, for every ordered pair of gaits (`gaitplan.library.switch` computes it). Version 3
adds the table's from-rest row (`switch.from_rest`): the expected transition of each gait's first
primitive from the settled rest state, what a plan's first edge does. A library is written as
the lowest version that holds it: 1 without a table, 2 with pairs only, 3 with the from-rest
row. Version 4 adds `short_primitives`: each gait's expected steady transition over primitives
shorter than `primitive_duration_s` (`gaitplan.library.short_primitives` measures them), so a
planner can choose a gait and a duration, and `speed_bin_edges_m_s`, the second axis of a 2-D
behaviour space; a version-4 library has either or both, and any switch table (pairs, with or
without the from-rest row) or none.
`libraries/README.md` documents every key.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated

import numpy as np
from pydantic import Field, StringConstraints, model_validator

from gaitplan.errors import GaitplanError, InputError, LibraryFormatError
from gaitplan.evaluate.outcome import Transition
from gaitplan.files import load_json, short, write_json_atomic
from gaitplan.robots import get_robot, robot_names
from gaitplan.robots.shipped import shipped_path
from gaitplan.robots.spec import RobotSpec
from gaitplan.validation import FileModel, validate
from gaitplan.worlds import EARTH, World, world_from_record

SCHEMA_VERSION = 4  # what a library with short primitives is written as
# 1: no switch table; 2: pairs only; 3: pairs and the from-rest row; 4: short primitives (with
# any switch table or none)
READ_VERSIONS = (1, 2, 3, 4)


@dataclass(frozen=True)
class RobotHeader:
    """What a library (or archive) says about its robot: name, model hash, parameter names and
    bounds, yaw-rate bin edges (deg/s), primitive duration (s) and, for a 2-D behaviour space,
    speed bin edges (m/s; () for yaw-rate bins only)."""

    robot: str
    model_hash: str
    param_names: tuple[str, ...]
    param_bounds: tuple[tuple[float, float], ...]
    bin_edges_deg_s: tuple[float, ...]
    primitive_duration_s: float
    speed_bin_edges_m_s: tuple[float, ...]


def robot_header(spec: RobotSpec) -> dict:
    """`RobotHeader`'s fields for `spec`, as keyword arguments."""
    return dict(
        robot=spec.name,
        model_hash=spec.model_hash(),
        param_names=spec.param_names,
        param_bounds=tuple((p.low, p.high) for p in spec.params),
        bin_edges_deg_s=spec.yaw_rate_bin_edges_deg_s,
        primitive_duration_s=spec.primitive_duration_s,
        speed_bin_edges_m_s=spec.speed_bin_edges_m_s,
    )


def header_dict(record: RobotHeader) -> dict:
    """`RobotHeader`'s fields of a library or archive, JSON-ready."""
    return {
        "robot": record.robot,
        "model_hash": record.model_hash,
        "param_names": list(record.param_names),
        "param_bounds": [list(b) for b in record.param_bounds],
        "bin_edges_deg_s": list(record.bin_edges_deg_s),
        "primitive_duration_s": record.primitive_duration_s,
        **(
            {"speed_bin_edges_m_s": list(record.speed_bin_edges_m_s)}
            if record.speed_bin_edges_m_s
            else {}
        ),
    }


@dataclass(frozen=True)
class Gait:
    """The library's gait for one bin."""

    bin: int
    params: tuple[float, ...]
    forward_velocity_m_s: float
    yaw_rate_deg_s: float
    transition: Transition
    n_evaluations: int  # evaluations that had landed in this bin when the library was written

    def to_dict(self) -> dict:
        return {
            "bin": self.bin,
            "params": list(self.params),
            "forward_velocity_m_s": self.forward_velocity_m_s,
            "yaw_rate_deg_s": self.yaw_rate_deg_s,
            "transition": self.transition.to_dict(),
            "n_evaluations": self.n_evaluations,
        }


@dataclass(frozen=True)
class Provenance:
    """How the library was made."""

    method: str
    seed: int
    budget: int
    evaluations_used: int
    wall_time_s: float
    gaitplan_version: str
    source_hash: str | None = None  # gaitplan.source.source_hash() of the code that built it

    def to_dict(self) -> dict:
        return dict(self.__dict__)


@dataclass(frozen=True)
class SwitchTable:
    """Expected motion of gait j's first primitive after gait i ran at steady state.

    `transitions[i][j]` is a `Transition` (mean dx m, dy m, dθ rad and 3×3 covariance, in the
    frame of the pose the switch starts from) with i, j indices into the library's `gaits`
    (bin order); the diagonal is None: i → i is gait i's own steady `transition` (derived, not
    stored). Each entry pools `n_starts` × `n_snapshots` simulated switches; `n_simulated` counts
    the primitives the table took (outside any build's evaluation budget) and `n_dropped` the
    switches left out because the simulation diverged. `from_rest[j]` (version 3; None before)
    is gait j's first primitive from the settled rest state, in the rest pose's frame, pooled over
    `n_rest_starts` CPG starts.
    """

    seed: int
    n_starts: int
    n_snapshots: int
    n_simulated: int
    n_dropped: int
    transitions: tuple[tuple[Transition | None, ...], ...]
    from_rest: tuple[Transition, ...] | None = None
    n_rest_starts: int | None = None

    def to_dict(self) -> dict:
        rest = {}
        if self.from_rest is not None:
            rest = {
                "n_rest_starts": self.n_rest_starts,
                "from_rest": [t.to_dict() for t in self.from_rest],
            }
        return {
            "seed": self.seed,
            "n_starts": self.n_starts,
            "n_snapshots": self.n_snapshots,
            "n_simulated": self.n_simulated,
            "n_dropped": self.n_dropped,
            "transitions": [
                [None if t is None else t.to_dict() for t in row] for row in self.transitions
            ],
            **rest,
        }


@dataclass(frozen=True)
class ShortPrimitives:
    """Each gait's expected steady motion over primitives shorter than the library's.

    `transitions[i][k]` is gait i's (index into the library's `gaits`) over `durations_s[k]`
    (ascending, each shorter than `primitive_duration_s`), measured as its steady `transition`
    is: every window of that length, 0.25 s apart, of the evaluator's measurement period, pooled
    over `n_starts` CPG starts from ``SeedSequence([seed, bin])``; `n_simulated` counts the
    rollouts (outside any build's evaluation budget)."""

    durations_s: tuple[float, ...]
    seed: int
    n_simulated: int
    transitions: tuple[tuple[Transition, ...], ...]

    def to_dict(self) -> dict:
        return {
            "durations_s": list(self.durations_s),
            "seed": self.seed,
            "n_simulated": self.n_simulated,
            "transitions": [[t.to_dict() for t in row] for row in self.transitions],
        }


@dataclass(frozen=True)
class GaitLibrary(RobotHeader):
    """A robot's gaits, one per populated bin, sorted by bin.

    Its first fields are the `RobotHeader`'s."""

    gaits: tuple[Gait, ...]
    provenance: Provenance
    world: dict | None = None  # `World.record()` of where it was learned; None: Earth, flat
    switch: SwitchTable | None = None  # version 2: the gait-switch table; None: version 1
    short_primitives: ShortPrimitives | None = None  # version 4

    @classmethod
    def for_robot(
        cls, spec: RobotSpec, gaits, provenance: Provenance, world: dict | None = None
    ) -> GaitLibrary:
        gaits = tuple(sorted(gaits, key=lambda g: g.bin))
        bins = [g.bin for g in gaits]
        if len(set(bins)) != len(bins):
            raise ValueError("a library holds at most one gait per bin")
        return cls(**robot_header(spec), gaits=gaits, provenance=provenance, world=world)

    @property
    def n_bins(self) -> int:
        """Behaviour cells: yaw-rate bins × speed bins (`RobotSpec.n_bins`)."""
        n_speed = max(1, len(self.speed_bin_edges_m_s) - 1)
        return (len(self.bin_edges_deg_s) - 1) * n_speed

    @property
    def schema_version(self) -> int:
        if self.short_primitives is not None or self.speed_bin_edges_m_s:
            return 4
        if self.switch is None:
            return 1
        return 2 if self.switch.from_rest is None else 3

    def primitives(self) -> list[tuple[Gait, Transition]]:
        """Every primitive a planner can run: each gait over `primitive_duration_s` (bin
        order), then each over each short duration in turn (version 4)."""
        out = [(g, g.transition) for g in self.gaits]
        if self.short_primitives is not None:
            rows = self.short_primitives.transitions
            for k in range(len(self.short_primitives.durations_s)):
                out += [(g, row[k]) for g, row in zip(self.gaits, rows)]
        return out

    def switch_transition(self, i: int, j: int) -> Transition:
        """Expected transition of gait `j` (index into `gaits`) right after gait `i`: the switch
        table's entry, or gait j's steady one when i == j or the library has no table."""
        if self.switch is None or i == j:
            return self.gaits[j].transition
        return self.switch.transitions[i][j]

    def to_dict(self) -> dict:
        return {
            "schema_version": self.schema_version,
            **header_dict(self),
            "gaits": [g.to_dict() for g in self.gaits],
            "provenance": self.provenance.to_dict(),
            **({} if self.world is None else {"world": self.world}),
            **({} if self.switch is None else {"switch": self.switch.to_dict()}),
            **(
                {}
                if self.short_primitives is None
                else {"short_primitives": self.short_primitives.to_dict()}
            ),
        }

    @property
    def learned_in(self) -> World:
        """The world the library was learned in (Earth, flat, for a file without `world`)."""
        return EARTH if self.world is None else world_from_record(self.world, "library world")

    def save(self, path: str | Path) -> None:
        write_json_atomic(path, self.to_dict())


# ---------------------------------------------------------------- loading and validation


MAX_SPEED_M_S = 100.0  # no gait of a legged, wheeled or rolling robot is faster
MAX_COVARIANCE = 1e6


class _TransitionFile(FileModel):
    dx_m: float
    dy_m: float
    dtheta_rad: Annotated[float, Field(ge=-1e3, le=1e3)]
    duration_s: Annotated[float, Field(gt=0)]
    cov: Annotated[
        list[
            Annotated[
                list[Annotated[float, Field(ge=-MAX_COVARIANCE, le=MAX_COVARIANCE)]],
                Field(min_length=3, max_length=3),
            ]
        ],
        Field(min_length=3, max_length=3),
    ]

    @model_validator(mode="after")
    def _plausible(self) -> _TransitionFile:
        distance_m = math.hypot(self.dx_m, self.dy_m)
        if distance_m > MAX_SPEED_M_S * self.duration_s:
            raise ValueError(
                f"moves {distance_m:.3g} m in {self.duration_s:g} s, over {MAX_SPEED_M_S:g} m/s"
            )
        cov = np.asarray(self.cov)
        if not np.allclose(cov, cov.T, rtol=1e-6, atol=1e-12):
            raise ValueError("cov must be symmetric")
        if np.linalg.eigvalsh(cov).min() < -1e-9 * max(1.0, float(np.abs(cov).max())):
            raise ValueError("cov must be positive semi-definite")
        return self


class _SwitchFile(FileModel):
    seed: Annotated[int, Field(ge=0, lt=2**63)]
    n_starts: Annotated[int, Field(ge=1, le=1000)]
    n_snapshots: Annotated[int, Field(ge=1, le=100_000)]
    n_simulated: Annotated[int, Field(ge=0)]
    n_dropped: Annotated[int, Field(ge=0)]
    transitions: Annotated[list[list[_TransitionFile | None]], Field(max_length=10_000)]
    n_rest_starts: Annotated[int, Field(ge=2, le=1000)] | None = None  # version 3
    from_rest: Annotated[list[_TransitionFile], Field(max_length=10_000)] | None = None  # v3


class _ShortPrimitivesFile(FileModel):
    durations_s: Annotated[list[Annotated[float, Field(gt=0)]], Field(min_length=1, max_length=16)]
    seed: Annotated[int, Field(ge=0, lt=2**63)]
    n_simulated: Annotated[int, Field(ge=0)]
    transitions: Annotated[list[list[_TransitionFile]], Field(max_length=10_000)]


class _GaitFile(FileModel):
    bin: Annotated[int, Field(ge=0)]
    params: list[float]
    forward_velocity_m_s: Annotated[float, Field(ge=-MAX_SPEED_M_S, le=MAX_SPEED_M_S)]
    yaw_rate_deg_s: float
    transition: _TransitionFile
    n_evaluations: Annotated[int, Field(ge=0)]


class _ProvenanceFile(FileModel):
    method: Annotated[str, StringConstraints(min_length=1, max_length=64)]
    seed: Annotated[int, Field(ge=0, lt=2**63)]
    budget: Annotated[int, Field(ge=0)]
    evaluations_used: Annotated[int, Field(ge=0)]
    wall_time_s: Annotated[float, Field(ge=0)]
    gaitplan_version: Annotated[str, StringConstraints(min_length=1, max_length=64)]
    source_hash: Annotated[str, StringConstraints(min_length=1, max_length=64)] | None = None


class HeaderFile(FileModel):
    """The robot header a library and an archive share (`checked_robot` checks it)."""

    robot: Annotated[str, StringConstraints(min_length=1, max_length=200)]
    model_hash: Annotated[str, StringConstraints(min_length=1, max_length=64)]
    param_names: list[str]
    param_bounds: list[Annotated[list[float], Field(min_length=2, max_length=2)]]
    bin_edges_deg_s: list[float]
    primitive_duration_s: Annotated[float, Field(gt=0)]
    speed_bin_edges_m_s: list[float] | None = None  # a 2-D behaviour space (version 4)


class _LibraryFile(HeaderFile):
    schema_version: int
    gaits: Annotated[list[_GaitFile], Field(max_length=10_000)]
    provenance: _ProvenanceFile
    world: dict | None = None  # optional (files before worlds are Earth); checked on load
    switch: _SwitchFile | None = None  # version 2 on; checked against `gaits` on load
    short_primitives: _ShortPrimitivesFile | None = None  # version 4; checked on load


def _fail(source: str, key: str, expected: str, got: object) -> LibraryFormatError:
    return LibraryFormatError(f"{source}: {key} must be {expected}, got {short(got)}")


def _unknown_robot(source: str, robot: str, exc: GaitplanError) -> str:
    """Why a library's robot does not resolve, and how to name its file."""
    if shipped_path(robot) is not None:  # shipped, but its file does not load
        return f"{source}: robot {robot!r}: {exc}"
    return (
        f"{source}: robot {robot!r} is not a registered robot (known: "
        f"{', '.join(robot_names())}); a library built from a robot file needs that file: "
        f"gaitplan show LIBRARY --robot FILE"
    )


def library_from_dict(d, source: str = "library", spec: RobotSpec | None = None) -> GaitLibrary:
    """Validate a parsed library against its schema and its robot; LibraryFormatError naming
    the first bad field (the checks are listed in `libraries/README.md`)."""
    if isinstance(d, dict) and "schema_version" in d:
        version = d["schema_version"]
        if type(version) is not int or version not in READ_VERSIONS:
            raise _fail(
                source,
                "schema_version",
                ", ".join(map(str, READ_VERSIONS[:-1]))
                + f" or {READ_VERSIONS[-1]}"
                + f" (this gaitplan reads versions {', '.join(map(str, READ_VERSIONS))})",
                version,
            )
    f = validate(_LibraryFile, d, source, LibraryFormatError)
    spec = checked_robot(f, source, spec)
    edges = tuple(f.bin_edges_deg_s)
    if f.speed_bin_edges_m_s is not None and f.schema_version != 4:
        raise LibraryFormatError(
            f"{source}: speed_bin_edges_m_s is not part of schema_version {f.schema_version} "
            "(a library of a 2-D behaviour space is schema_version 4)"
        )
    gaits, seen = [], set()
    for i, g in enumerate(f.gaits):
        key = f"gaits[{i}]"
        if g.bin >= spec.n_bins:
            raise _fail(source, f"{key}.bin", f"an integer < {spec.n_bins}", g.bin)
        if g.bin in seen:
            raise LibraryFormatError(f"{source}: {key}.bin {g.bin} appears twice")
        seen.add(g.bin)
        if len(g.params) != spec.n_params:
            raise _fail(source, f"{key}.params", f"a list of {spec.n_params} numbers", g.params)
        for p, v in zip(spec.params, g.params):
            if not p.low <= v <= p.high:
                raise _fail(
                    source, f"{key}.params ({p.name})", f"within [{p.low:g}, {p.high:g}]", v
                )
        (low, high), speed = spec.bin_ranges(g.bin)
        if not low <= g.yaw_rate_deg_s < high:
            raise _fail(
                source, f"{key}.yaw_rate_deg_s", f"in its bin [{low:g}, {high:g})", g.yaw_rate_deg_s
            )
        if speed is not None and not speed[0] <= g.forward_velocity_m_s < speed[1]:
            raise _fail(
                source,
                f"{key}.forward_velocity_m_s",
                f"in its bin's speeds [{speed[0]:g}, {speed[1]:g})",
                g.forward_velocity_m_s,
            )
        t = g.transition
        _one_primitive(t, f, source, f"{key}.transition")
        gaits.append(
            Gait(
                bin=g.bin,
                params=tuple(g.params),
                forward_velocity_m_s=g.forward_velocity_m_s,
                yaw_rate_deg_s=g.yaw_rate_deg_s,
                transition=_transition(t),
                n_evaluations=g.n_evaluations,
            )
        )
    gaits = sorted(gaits, key=lambda g: g.bin)
    tables = f.switch is not None or f.short_primitives is not None
    if [g.bin for g in gaits] != [g.bin for g in f.gaits] and tables:
        raise LibraryFormatError(
            f"{source}: gaits must be sorted by bin in a schema_version {f.schema_version} "
            "library (the switch table's and short primitives' rows follow them)"
        )
    return GaitLibrary(
        robot=f.robot,
        model_hash=f.model_hash,
        param_names=tuple(f.param_names),
        param_bounds=tuple(tuple(b) for b in f.param_bounds),
        bin_edges_deg_s=edges,
        primitive_duration_s=f.primitive_duration_s,
        speed_bin_edges_m_s=tuple(f.speed_bin_edges_m_s or ()),
        gaits=tuple(gaits),
        provenance=Provenance(**f.provenance.model_dump()),
        world=_checked_world(f.world, source),
        switch=_checked_switch(f, source),
        short_primitives=_checked_short_primitives(f, source),
    )


def checked_robot(f: HeaderFile, source: str, spec: RobotSpec | None) -> RobotSpec:
    """The robot a parsed library (or archive) `f` is for, checked: registered (or `spec`),
    the current model hash, and the robot's own parameters, bounds, bins and primitive
    duration (LibraryFormatError naming the key)."""
    if spec is None:
        try:
            spec = get_robot(f.robot)
        except GaitplanError as exc:
            raise LibraryFormatError(_unknown_robot(source, f.robot, exc)) from None
    elif f.robot != spec.name:
        raise LibraryFormatError(
            f"{source}: library is for robot {f.robot!r}, expected {spec.name!r}"
        )
    if f.model_hash != spec.model_hash():
        raise LibraryFormatError(
            f"{source}: model_hash {f.model_hash} does not match the current {spec.name} model "
            f"({spec.model_hash()}); rebuild the library"
        )
    if f.param_names != list(spec.param_names):
        raise _fail(source, "param_names", f"{list(spec.param_names)}", f.param_names)
    robot_bounds = [[p.low, p.high] for p in spec.params]
    if f.param_bounds != robot_bounds:
        raise _fail(
            source, "param_bounds", f"the {spec.name} bounds {robot_bounds}", f.param_bounds
        )
    edges = tuple(f.bin_edges_deg_s)
    if edges != spec.yaw_rate_bin_edges_deg_s:
        raise _fail(
            source,
            "bin_edges_deg_s",
            f"the {spec.name} bins {list(spec.yaw_rate_bin_edges_deg_s)}",
            list(edges),
        )
    speed = tuple(f.speed_bin_edges_m_s or ())
    if speed != spec.speed_bin_edges_m_s:
        raise _fail(
            source,
            "speed_bin_edges_m_s",
            f"the {spec.name} speed bins {list(spec.speed_bin_edges_m_s) or 'absent'}",
            list(speed) or None,
        )
    if f.primitive_duration_s != spec.primitive_duration_s:
        raise _fail(
            source,
            "primitive_duration_s",
            f"{spec.name}'s {spec.primitive_duration_s:g}",
            f.primitive_duration_s,
        )
    return spec


def _checked_switch(f: _LibraryFile, source: str) -> SwitchTable | None:
    """The switch table, present exactly in version 2, n×n over the gaits with None exactly on
    the diagonal and every entry one primitive long (LibraryFormatError naming the key); in
    version 4, optional, with or without the from-rest row."""
    if f.schema_version == 4 and f.switch is None:
        return None
    if f.schema_version == 1:
        if f.switch is not None:
            raise LibraryFormatError(
                f"{source}: switch is not part of schema_version 1 (a library with a switch "
                "table is schema_version 2)"
            )
        return None
    s = f.switch
    if s is None:
        raise LibraryFormatError(
            f"{source}: switch is missing (schema_version {f.schema_version} has one)"
        )
    from_rest = _checked_from_rest(f, source)
    n = len(f.gaits)
    if len(s.transitions) != n:
        raise _fail(
            source, "switch.transitions", f"{n} rows, one per gait", f"{len(s.transitions)} rows"
        )
    rows = []
    for i, row in enumerate(s.transitions):
        key = f"switch.transitions[{i}]"
        if len(row) != n:
            raise _fail(source, key, f"{n} entries, one per gait", f"{len(row)} entries")
        entries = []
        for j, t in enumerate(row):
            where = f"{key}[{j}]"
            if (t is None) != (i == j):
                expected = "null (i -> i is the gait's own transition)" if i == j else "an object"
                raise _fail(source, where, expected, None if t is None else "an object")
            if t is not None:
                _one_primitive(t, f, source, where)
            entries.append(None if t is None else _transition(t))
        rows.append(tuple(entries))
    return SwitchTable(
        s.seed, s.n_starts, s.n_snapshots, s.n_simulated, s.n_dropped, tuple(rows), from_rest,
        s.n_rest_starts,
    )  # fmt: skip


def _checked_from_rest(f: _LibraryFile, source: str) -> tuple[Transition, ...] | None:
    """The from-rest row: present in version 3, optional in 4 (with `n_rest_starts`), one entry per
    gait, each one primitive long (LibraryFormatError naming the key)."""
    s = f.switch
    present = [key for key in ("from_rest", "n_rest_starts") if getattr(s, key) is not None]
    if f.schema_version == 2:
        if present:
            raise LibraryFormatError(
                f"{source}: switch.{present[0]} is not part of schema_version 2 (a library with "
                "the from-rest row is schema_version 3)"
            )
        return None
    if f.schema_version == 4 and not present:
        return None
    for key in ("from_rest", "n_rest_starts"):
        if key not in present:
            raise LibraryFormatError(
                f"{source}: switch.{key} is missing (schema_version {f.schema_version} has it)"
            )
    n = len(f.gaits)
    if len(s.from_rest) != n:
        raise _fail(
            source, "switch.from_rest", f"{n} entries, one per gait", f"{len(s.from_rest)} entries"
        )
    for j, t in enumerate(s.from_rest):
        _one_primitive(t, f, source, f"switch.from_rest[{j}]")
    return tuple(_transition(t) for t in s.from_rest)


def _checked_short_primitives(f: _LibraryFile, source: str) -> ShortPrimitives | None:
    """The short primitives: only in version 4 (required there without speed bins), with ascending durations each
    shorter than `primitive_duration_s` and one transition per gait and duration, each as long
    as its duration (LibraryFormatError naming the key)."""
    s = f.short_primitives
    if f.schema_version != 4:
        if s is not None:
            raise LibraryFormatError(
                f"{source}: short_primitives is not part of schema_version {f.schema_version} "
                "(a library with short primitives is schema_version 4)"
            )
        return None
    if s is None:
        if f.speed_bin_edges_m_s is not None:
            return None
        raise LibraryFormatError(
            f"{source}: short_primitives is missing (a schema_version 4 library has it, or "
            "speed_bin_edges_m_s, or both)"
        )
    durations = tuple(s.durations_s)
    if list(durations) != sorted(set(durations)) or durations[-1] >= f.primitive_duration_s:
        raise _fail(
            source,
            "short_primitives.durations_s",
            f"ascending durations, each shorter than primitive_duration_s "
            f"{f.primitive_duration_s:g}",
            list(durations),
        )
    n = len(f.gaits)
    if len(s.transitions) != n:
        raise _fail(
            source,
            "short_primitives.transitions",
            f"{n} rows, one per gait",
            f"{len(s.transitions)} rows",
        )
    rows = []
    for i, row in enumerate(s.transitions):
        key = f"short_primitives.transitions[{i}]"
        if len(row) != len(durations):
            raise _fail(
                source, key, f"{len(durations)} entries, one per duration", f"{len(row)} entries"
            )
        for k, (t, d) in enumerate(zip(row, durations)):
            if t.duration_s != d:
                raise _fail(
                    source, f"{key}[{k}].duration_s", f"durations_s[{k}] {d:g}", t.duration_s
                )
        rows.append(tuple(_transition(t) for t in row))
    return ShortPrimitives(durations, s.seed, s.n_simulated, tuple(rows))


def _one_primitive(t: _TransitionFile, f: _LibraryFile, source: str, where: str) -> None:
    """LibraryFormatError unless transition `t` (at key `where`) lasts one primitive."""
    if t.duration_s != f.primitive_duration_s:
        raise _fail(
            source,
            f"{where}.duration_s",
            f"primitive_duration_s {f.primitive_duration_s:g}",
            t.duration_s,
        )


def _transition(t: _TransitionFile) -> Transition:
    return Transition(
        t.dx_m, t.dy_m, t.dtheta_rad, t.duration_s, tuple(tuple(row) for row in t.cov)
    )


def _checked_world(record: dict | None, source: str) -> dict | None:
    """The library's world record, validated (LibraryFormatError naming `world`)."""
    if record is None:
        return None
    try:
        world_from_record(record, f"{source}: world")
    except InputError as e:
        raise LibraryFormatError(str(e)) from None
    return record


def load_library(path: str | Path, spec: RobotSpec | str | None = None) -> GaitLibrary:
    """Read and validate a library file; `spec` (a `RobotSpec` or a registered robot's name)
    pins the robot it must be for."""
    if isinstance(spec, str) and spec:
        spec = get_robot(spec)
    elif spec is not None and not isinstance(spec, RobotSpec):
        raise InputError(
            f"spec must be a RobotSpec, a robot's name or None, got {type(spec).__name__}",
            parameter="spec",
        )
    return library_from_dict(load_json(path, error=LibraryFormatError), str(path), spec)
