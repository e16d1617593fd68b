"""The builder's archive: every gait a build evaluated, kept beside its library.

A library keeps one gait per yaw-rate bin (the fastest stable one); the archive keeps all of
the run's evaluations, so that after damage an adapter can choose among gaits the builder saw
and discarded. (Not the pyribs grid of `gaitplan.learn.archive`, which holds one elite per bin.)
Each entry is the evaluator's `GaitOutcome`: CPG parameters, measured steady-state forward
velocity and yaw rate, stability, bin, and the expected SE(2) motion over one primitive of the
library's duration (mean dx m, dy m, dθ rad and its 3×3 covariance), exactly as the run store
holds it, so a library gait appears with the same numbers.

File: JSON, `archive_schema_version` 1, one column per quantity (``gaits.dx_m`` is a list of n
numbers), written atomically and compactly; loading validates every key and names the file and
the key of the first failure. `libraries/README.md` documents the keys.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated

import numpy as np
from pydantic import Field

from gaitplan.errors import LibraryFormatError
from gaitplan.evaluate.outcome import GaitOutcome, Transition
from gaitplan.files import load_json, short, write_atomic
from gaitplan.library.format import (
    MAX_COVARIANCE,
    MAX_SPEED_M_S,
    GaitLibrary,
    HeaderFile,
    Provenance,
    RobotHeader,
    _checked_world,
    _ProvenanceFile,
    checked_robot,
    header_dict,
    robot_header,
)
from gaitplan.robots import get_robot
from gaitplan.robots.spec import RobotSpec
from gaitplan.validation import FileModel, validate

ARCHIVE_VERSION = 1
MAX_GAITS = 1_000_000
COLUMNS = (
    "eval_index", "eval_seed", "params", "forward_velocity_m_s", "yaw_rate_deg_s",
    "yaw_rate_spread_deg_s", "stable", "tipped", "diverged", "bin", "dx_m", "dy_m",
    "dtheta_rad", "cov",
)  # fmt: skip


@dataclass(frozen=True)
class GaitArchive(RobotHeader):
    """Every evaluation of one build, in the order the run finished them.

    `eval_index[k]` is entry k's index in the run's sequence of asks; `outcomes[k]` is what
    the evaluator measured (its `seed` is the evaluation's start seed). The header is the
    library's (`RobotHeader`), then provenance and world.
    """

    provenance: Provenance
    eval_index: tuple[int, ...]
    outcomes: tuple[GaitOutcome, ...]
    world: dict | None = None

    @classmethod
    def for_robot(
        cls, spec: RobotSpec, eval_index, outcomes, provenance: Provenance, world: dict | None
    ) -> GaitArchive:
        return cls(
            **robot_header(spec),
            provenance=provenance,
            eval_index=tuple(eval_index),
            outcomes=tuple(outcomes),
            world=world,
        )

    def __len__(self) -> int:
        return len(self.outcomes)

    def params(self) -> np.ndarray:
        """CPG parameters, ``(n_gaits, n_params)``, in the robot's units."""
        shape = (len(self), len(self.param_names))
        return np.array([o.params for o in self.outcomes], dtype=float).reshape(shape)

    def motion(self) -> np.ndarray:
        """Expected motion per primitive, ``(n_gaits, 3)``: dx m, dy m, dθ rad."""
        t = [o.transition for o in self.outcomes]
        return np.array([(a.dx_m, a.dy_m, a.dtheta_rad) for a in t], dtype=float).reshape(-1, 3)

    def stable(self) -> np.ndarray:
        """``(n_gaits,)`` bool: the evaluator called the gait stable."""
        return np.array([o.stable for o in self.outcomes], dtype=bool)

    def rows_of(self, library: GaitLibrary) -> tuple[int, ...]:
        """The entry of each of `library`'s gaits (bin order): same parameters, velocity, yaw
        rate and transition; LibraryFormatError when a gait is not in the archive (another run)."""
        if (library.robot, library.model_hash) != (self.robot, self.model_hash):
            raise LibraryFormatError(
                f"library of {library.robot} ({library.model_hash}) is not of the archive's "
                f"robot {self.robot} ({self.model_hash})"
            )
        where = {}
        for k, o in enumerate(self.outcomes):
            where.setdefault((o.params, o.forward_velocity_m_s, o.yaw_rate_deg_s), k)
        rows = []
        for g in library.gaits:
            k = where.get((g.params, g.forward_velocity_m_s, g.yaw_rate_deg_s))
            if k is None or self.outcomes[k].transition != g.transition:
                raise LibraryFormatError(
                    f"the library's gait of bin {g.bin} is not in the archive (another run?)"
                )
            rows.append(k)
        return tuple(rows)

    def to_dict(self) -> dict:
        o, t = self.outcomes, [x.transition for x in self.outcomes]
        gaits = {
            "eval_index": list(self.eval_index),
            "eval_seed": [x.seed for x in o],
            "params": [list(x.params) for x in o],
            "forward_velocity_m_s": [x.forward_velocity_m_s for x in o],
            "yaw_rate_deg_s": [x.yaw_rate_deg_s for x in o],
            "yaw_rate_spread_deg_s": [x.yaw_rate_spread_deg_s for x in o],
            "stable": [x.stable for x in o],
            "tipped": [x.tipped for x in o],
            "diverged": [x.diverged for x in o],
            "bin": [x.bin for x in o],
            "dx_m": [x.dx_m for x in t],
            "dy_m": [x.dy_m for x in t],
            "dtheta_rad": [x.dtheta_rad for x in t],
            "cov": [[list(row) for row in x.cov] for x in t],
        }
        return {
            "archive_schema_version": ARCHIVE_VERSION,
            **header_dict(self),
            "provenance": self.provenance.to_dict(),
            **({} if self.world is None else {"world": self.world}),
            "n_gaits": len(self),
            "gaits": gaits,
        }

    def save(self, path: str | Path) -> None:
        """Write compact JSON atomically (one line: the columns of 4,000 gaits take ~2 MB)."""
        text = json.dumps(self.to_dict(), separators=(",", ":"), allow_nan=False)
        write_atomic(path, text + "\n")


# ---------------------------------------------------------------- loading and validation

Floats = Annotated[list[float], Field(max_length=MAX_GAITS)]
Flags = Annotated[list[bool], Field(max_length=MAX_GAITS)]
Row3 = Annotated[list[float], Field(min_length=3, max_length=3)]


class _ColumnsFile(FileModel):
    eval_index: Annotated[list[Annotated[int, Field(ge=0, lt=2**63)]], Field(max_length=MAX_GAITS)]
    eval_seed: Annotated[list[Annotated[int, Field(ge=0, lt=2**63)]], Field(max_length=MAX_GAITS)]
    params: Annotated[list[list[float]], Field(max_length=MAX_GAITS)]
    forward_velocity_m_s: Floats
    yaw_rate_deg_s: Floats
    yaw_rate_spread_deg_s: Floats
    stable: Flags
    tipped: Flags
    diverged: Flags
    bin: Annotated[list[Annotated[int, Field(ge=0)] | None], Field(max_length=MAX_GAITS)]
    dx_m: Floats
    dy_m: Floats
    dtheta_rad: Floats
    cov: Annotated[
        list[Annotated[list[Row3], Field(min_length=3, max_length=3)]], Field(max_length=MAX_GAITS)
    ]


class _ArchiveFile(HeaderFile):
    archive_schema_version: int
    provenance: _ProvenanceFile
    world: dict | None = None
    n_gaits: Annotated[int, Field(ge=0, le=MAX_GAITS)]
    gaits: _ColumnsFile


def _fail(source: str, key: str, expected: str, got: object) -> LibraryFormatError:
    return LibraryFormatError(f"{source}: {key} must be {expected}, got {short(got)}")


def archive_from_dict(d, source: str = "archive", spec: RobotSpec | None = None) -> GaitArchive:
    """Validate a parsed archive against its schema and its robot; LibraryFormatError naming
    `source` and the first bad key (``gaits.params[17] (nu)``)."""
    if isinstance(d, dict) and "schema_version" in d and "archive_schema_version" not in d:
        raise LibraryFormatError(
            f"{source}: a gait library (schema_version), not an archive (archive_schema_version)"
        )
    if isinstance(d, dict) and "archive_schema_version" in d:
        version = d["archive_schema_version"]
        if type(version) is not int or version != ARCHIVE_VERSION:
            raise _fail(source, "archive_schema_version", f"{ARCHIVE_VERSION}", version)
    f = validate(_ArchiveFile, d, source, LibraryFormatError)
    spec = checked_robot(f, source, spec)
    g, n = f.gaits, f.n_gaits
    for name in COLUMNS:
        if len(getattr(g, name)) != n:
            raise _fail(source, f"gaits.{name}", f"{n} entries (n_gaits)", len(getattr(g, name)))
    used = f.provenance.evaluations_used
    if used != n:
        raise _fail(source, "provenance.evaluations_used", f"n_gaits {n}", used)
    if len(set(g.eval_index)) != n:
        raise LibraryFormatError(f"{source}: gaits.eval_index holds an index twice")
    for k, row in enumerate(g.params):
        if len(row) != spec.n_params:
            raise _fail(source, f"gaits.params[{k}]", f"a list of {spec.n_params} numbers", row)
        for p, v in zip(spec.params, row):
            if not p.low <= v <= p.high:
                where, expected = f"gaits.params[{k}] ({p.name})", f"within [{p.low:g}, {p.high:g}]"
                raise _fail(source, where, expected, v)
    for k, b in enumerate(g.bin):
        if b is not None and b != spec.bin_of(g.yaw_rate_deg_s[k], g.forward_velocity_m_s[k]):
            raise _fail(
                source, f"gaits.bin[{k}]", "null or the cell of its yaw rate (and speed)", b
            )
    _check_motion(g, f.primitive_duration_s, source)
    outcomes = [
        GaitOutcome(
            params=tuple(g.params[k]),
            seed=g.eval_seed[k],
            forward_velocity_m_s=g.forward_velocity_m_s[k],
            yaw_rate_deg_s=g.yaw_rate_deg_s[k],
            yaw_rate_spread_deg_s=g.yaw_rate_spread_deg_s[k],
            stable=g.stable[k],
            bin=g.bin[k],
            diverged=g.diverged[k],
            tipped=g.tipped[k],
            transition=Transition(
                g.dx_m[k],
                g.dy_m[k],
                g.dtheta_rad[k],
                f.primitive_duration_s,
                tuple(tuple(row) for row in g.cov[k]),
            ),
        )
        for k in range(n)
    ]
    return GaitArchive.for_robot(
        spec,
        g.eval_index,
        outcomes,
        Provenance(**f.provenance.model_dump()),
        _checked_world(f.world, source),
    )


def _check_motion(g: _ColumnsFile, duration_s: float, source: str) -> None:
    """Each entry's motion: at most `MAX_SPEED_M_S`, |dθ| at most 1,000 rad, and a symmetric
    positive semi-definite covariance with entries within ±`MAX_COVARIANCE`."""
    speed = np.hypot(g.dx_m, g.dy_m) / duration_s
    cov = np.array(g.cov, dtype=float).reshape(-1, 3, 3)
    checks = (
        ("dx_m", speed > MAX_SPEED_M_S, f"at most {MAX_SPEED_M_S:g} m/s over a primitive"),
        ("dtheta_rad", np.abs(g.dtheta_rad) > 1e3, "within ±1000"),
        ("cov", np.abs(cov).max(axis=(1, 2), initial=0) > MAX_COVARIANCE, "within ±1e6"),
        (
            "cov",
            ~np.isclose(cov, cov.transpose(0, 2, 1), rtol=1e-6, atol=1e-12).all(axis=(1, 2)),
            "symmetric",
        ),
    )
    for key, bad, expected in checks:
        if bad.any():
            k = int(np.argmax(bad))
            raise _fail(source, f"gaits.{key}[{k}]", expected, getattr(g, key)[k])
    if len(cov):
        smallest = np.linalg.eigvalsh(cov).min(axis=1)
        bad = smallest < -1e-9 * np.maximum(1.0, np.abs(cov).max(axis=(1, 2)))
        if bad.any():
            k = int(np.argmax(bad))
            raise _fail(source, f"gaits.cov[{k}]", "positive semi-definite", g.cov[k])


def load_archive(path: str | Path, spec: RobotSpec | str | None = None) -> GaitArchive:
    """Read and validate an archive file; `spec` (a `RobotSpec` or a registered robot's name)
    pins the robot it must be for."""
    if isinstance(spec, str) and spec:
        spec = get_robot(spec)
    return archive_from_dict(load_json(path, error=LibraryFormatError), str(path), spec)
