"""Gait-library file: JSON, `schema_version` 1, validated on load, written atomically.

A library holds at most one gait per yaw-rate bin of its robot, each with its CPG parameters,
measured steady-state motion and expected SE(2) transition per primitive. `libraries/README.md`
documents every key.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

from gaitplan.errors import LibraryFormatError
from gaitplan.evaluate.outcome import Transition
from gaitplan.files import write_json_atomic
from gaitplan.robots import get_robot
from gaitplan.robots.spec import RobotSpec

SCHEMA_VERSION = 1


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

    def to_dict(self) -> dict:
        return dict(self.__dict__)


@dataclass(frozen=True)
class GaitLibrary:
    """A robot's gaits, one per populated bin, sorted by bin."""

    robot: str
    model_hash: str
    param_names: tuple[str, ...]
    param_bounds: tuple[tuple[float, float], ...]
    bin_edges_deg_s: tuple[float, ...]
    primitive_duration_s: float
    gaits: tuple[Gait, ...]
    provenance: Provenance

    @classmethod
    def for_robot(cls, spec: RobotSpec, gaits, provenance: Provenance) -> GaitLibrary:
        gaits = tuple(sorted(gaits, key=lambda g: g.bin))
        bins = [g.bin for g in gaits]
        if len(set(bins)) != len(bins):
            raise ValueError("a library holds at most one gait per bin")
        return cls(
            robot=spec.name,
            model_hash=spec.model_hash(),
            param_names=spec.param_names,
            param_bounds=tuple((p.low, p.high) for p in spec.params),
            bin_edges_deg_s=spec.yaw_rate_bin_edges_deg_s,
            primitive_duration_s=spec.primitive_duration_s,
            gaits=gaits,
            provenance=provenance,
        )

    @property
    def n_bins(self) -> int:
        return len(self.bin_edges_deg_s) - 1

    def to_dict(self) -> dict:
        return {
            "schema_version": SCHEMA_VERSION,
            "robot": self.robot,
            "model_hash": self.model_hash,
            "param_names": list(self.param_names),
            "param_bounds": [list(b) for b in self.param_bounds],
            "bin_edges_deg_s": list(self.bin_edges_deg_s),
            "primitive_duration_s": self.primitive_duration_s,
            "gaits": [g.to_dict() for g in self.gaits],
            "provenance": self.provenance.to_dict(),
        }

    def save(self, path: str | Path) -> None:
        write_json_atomic(path, self.to_dict())


# ---------------------------------------------------------------- loading and validation


class _Checker:
    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, key: str, expected: str, got) -> None:
        shown = repr(got)
        if len(shown) > 60:
            shown = shown[:57] + "..."
        raise LibraryFormatError(f"{self.source}: {key} must be {expected}, got {shown}")

    def keys(self, obj, key: str, required: set[str]) -> dict:
        if not isinstance(obj, dict):
            self.fail(key or "the top level", "an object", obj)
        missing = sorted(required - obj.keys())
        extra = sorted(obj.keys() - required)
        where = f"{key}." if key else ""
        if missing:
            raise LibraryFormatError(f"{self.source}: missing key {where}{missing[0]}")
        if extra:
            raise LibraryFormatError(f"{self.source}: unexpected key {where}{extra[0]}")
        return obj

    def number(self, value, key: str) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.fail(key, "a number", value)
        if not math.isfinite(value):
            self.fail(key, "a finite number", value)
        return float(value)

    def integer(self, value, key: str, minimum: int = 0) -> int:
        if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
            self.fail(key, f"an integer >= {minimum}", value)
        return value

    def string(self, value, key: str) -> str:
        if not isinstance(value, str) or not value:
            self.fail(key, "a non-empty string", value)
        return value

    def numbers(self, value, key: str, length: int | None = None) -> tuple[float, ...]:
        if not isinstance(value, list) or (length is not None and len(value) != length):
            self.fail(key, f"a list of {length if length is not None else 'some'} numbers", value)
        return tuple(self.number(v, f"{key}[{i}]") for i, v in enumerate(value))


GAIT_KEYS = {
    "bin",
    "params",
    "forward_velocity_m_s",
    "yaw_rate_deg_s",
    "transition",
    "n_evaluations",
}
TRANSITION_KEYS = {"dx_m", "dy_m", "dtheta_rad", "duration_s", "cov"}
PROVENANCE_KEYS = {
    "method",
    "seed",
    "budget",
    "evaluations_used",
    "wall_time_s",
    "gaitplan_version",
}
TOP_KEYS = {
    "schema_version",
    "robot",
    "model_hash",
    "param_names",
    "param_bounds",
    "bin_edges_deg_s",
    "primitive_duration_s",
    "gaits",
    "provenance",
}


def library_from_dict(d, source: str = "library", spec: RobotSpec | None = None) -> GaitLibrary:
    """Validate a parsed library; LibraryFormatError naming the first bad field."""
    c = _Checker(source)
    if isinstance(d, dict) and "schema_version" in d and d["schema_version"] != SCHEMA_VERSION:
        c.fail(
            "schema_version",
            f"{SCHEMA_VERSION} (this gaitplan reads version {SCHEMA_VERSION})",
            d["schema_version"],
        )
    c.keys(d, "", TOP_KEYS)
    robot = c.string(d["robot"], "robot")
    if spec is None:
        try:
            spec = get_robot(robot)
        except Exception:
            raise LibraryFormatError(
                f"{source}: robot {robot!r} is not a registered robot"
            ) from None
    elif robot != spec.name:
        raise LibraryFormatError(
            f"{source}: library is for robot {robot!r}, expected {spec.name!r}"
        )
    model_hash = c.string(d["model_hash"], "model_hash")
    if model_hash != spec.model_hash():
        raise LibraryFormatError(
            f"{source}: model_hash {model_hash} does not match the current {spec.name} model "
            f"({spec.model_hash()}); rebuild the library"
        )
    names = d["param_names"]
    if names != list(spec.param_names):
        c.fail("param_names", f"{list(spec.param_names)}", names)
    bounds = d["param_bounds"]
    if not isinstance(bounds, list) or len(bounds) != spec.n_params:
        c.fail("param_bounds", f"a list of {spec.n_params} [low, high] pairs", bounds)
    bounds = tuple(c.numbers(b, f"param_bounds[{i}]", 2) for i, b in enumerate(bounds))
    edges = c.numbers(d["bin_edges_deg_s"], "bin_edges_deg_s")
    if edges != spec.yaw_rate_bin_edges_deg_s:
        c.fail(
            "bin_edges_deg_s",
            f"the {spec.name} bins {list(spec.yaw_rate_bin_edges_deg_s)}",
            list(edges),
        )
    duration = c.number(d["primitive_duration_s"], "primitive_duration_s")
    if duration <= 0:
        c.fail("primitive_duration_s", "> 0", duration)
    if not isinstance(d["gaits"], list):
        c.fail("gaits", "a list", d["gaits"])
    gaits = []
    seen = set()
    for i, g in enumerate(d["gaits"]):
        key = f"gaits[{i}]"
        c.keys(g, key, GAIT_KEYS)
        bin_index = c.integer(g["bin"], f"{key}.bin")
        if bin_index >= len(edges) - 1:
            c.fail(f"{key}.bin", f"an integer < {len(edges) - 1}", bin_index)
        if bin_index in seen:
            raise LibraryFormatError(f"{source}: {key}.bin {bin_index} appears twice")
        seen.add(bin_index)
        params = c.numbers(g["params"], f"{key}.params", spec.n_params)
        for p, v in zip(spec.params, params):
            if not p.low <= v <= p.high:
                c.fail(f"{key}.params ({p.name})", f"within [{p.low:g}, {p.high:g}]", v)
        t = c.keys(g["transition"], f"{key}.transition", TRANSITION_KEYS)
        cov = t["cov"]
        if not isinstance(cov, list) or len(cov) != 3:
            c.fail(f"{key}.transition.cov", "a 3x3 list of numbers", cov)
        cov = tuple(c.numbers(row, f"{key}.transition.cov[{r}]", 3) for r, row in enumerate(cov))
        transition = Transition(
            c.number(t["dx_m"], f"{key}.transition.dx_m"),
            c.number(t["dy_m"], f"{key}.transition.dy_m"),
            c.number(t["dtheta_rad"], f"{key}.transition.dtheta_rad"),
            c.number(t["duration_s"], f"{key}.transition.duration_s"),
            cov,
        )
        gaits.append(
            Gait(
                bin=bin_index,
                params=params,
                forward_velocity_m_s=c.number(
                    g["forward_velocity_m_s"], f"{key}.forward_velocity_m_s"
                ),
                yaw_rate_deg_s=c.number(g["yaw_rate_deg_s"], f"{key}.yaw_rate_deg_s"),
                transition=transition,
                n_evaluations=c.integer(g["n_evaluations"], f"{key}.n_evaluations"),
            )
        )
    p = c.keys(d["provenance"], "provenance", PROVENANCE_KEYS)
    provenance = Provenance(
        method=c.string(p["method"], "provenance.method"),
        seed=c.integer(p["seed"], "provenance.seed"),
        budget=c.integer(p["budget"], "provenance.budget"),
        evaluations_used=c.integer(p["evaluations_used"], "provenance.evaluations_used"),
        wall_time_s=c.number(p["wall_time_s"], "provenance.wall_time_s"),
        gaitplan_version=c.string(p["gaitplan_version"], "provenance.gaitplan_version"),
    )
    return GaitLibrary(
        robot=robot,
        model_hash=model_hash,
        param_names=tuple(names),
        param_bounds=bounds,
        bin_edges_deg_s=edges,
        primitive_duration_s=duration,
        gaits=tuple(sorted(gaits, key=lambda g: g.bin)),
        provenance=provenance,
    )


def load_library(path: str | Path, spec: RobotSpec | None = None) -> GaitLibrary:
    """Read and validate a library file; `spec` pins the robot it must be for."""
    path = Path(path)
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise LibraryFormatError(f"{path}: no such library file") from None
    except OSError as exc:
        raise LibraryFormatError(f"{path}: cannot read ({exc.strerror})") from None
    try:
        data = json.loads(text, parse_constant=_reject_constant(path))
    except json.JSONDecodeError as exc:
        raise LibraryFormatError(
            f"{path}: not valid JSON (line {exc.lineno}, column {exc.colno}: {exc.msg}); truncated?"
        ) from None
    return library_from_dict(data, str(path), spec)


def _reject_constant(path: Path):
    def reject(name: str):
        raise LibraryFormatError(f"{path}: {name} is not allowed in a library (non-finite number)")

    return reject
