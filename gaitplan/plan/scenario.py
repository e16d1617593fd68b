"""Planning problems as YAML files (format in DESIGN.md / README): loading validates every key.

Errors name the file and the key: ``scenarios/x.yaml: goal.radius must be > 0, got -1``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from gaitplan.errors import ScenarioError
from gaitplan.geometry import SE2
from gaitplan.robots import ROBOTS


@dataclass(frozen=True)
class Cylinder:
    x: float
    y: float
    radius_m: float
    height_m: float

    def clearance_m(self, x: float, y: float) -> float:
        """Distance from (x, y) to the cylinder's surface (negative inside)."""
        return math.hypot(x - self.x, y - self.y) - self.radius_m


@dataclass(frozen=True)
class Goal:
    x: float
    y: float
    radius_m: float

    def distance_m(self, x: float, y: float) -> float:
        """Distance from (x, y) to the goal disc (0 inside)."""
        return max(0.0, math.hypot(x - self.x, y - self.y) - self.radius_m)

    def contains(self, x: float, y: float) -> bool:
        return math.hypot(x - self.x, y - self.y) <= self.radius_m


@dataclass(frozen=True)
class Bounds:
    xmin: float
    xmax: float
    ymin: float
    ymax: float

    def contains(self, x: float, y: float, margin_m: float = 0.0) -> bool:
        return (
            self.xmin + margin_m <= x <= self.xmax - margin_m
            and self.ymin + margin_m <= y <= self.ymax - margin_m
        )


@dataclass(frozen=True)
class Scenario:
    name: str
    robot: str
    library_path: Path | None
    start: SE2
    goal: Goal
    bounds: Bounds
    obstacles: tuple[Cylinder, ...]
    planner_name: str | None = None
    time_limit_s: float | None = None
    seed: int = 0
    source: str = "<scenario>"
    extra: dict = field(default_factory=dict)


TOP_KEYS = {"name", "robot", "library", "start", "goal", "bounds", "obstacles", "planner", "seed"}
REQUIRED = {"name", "robot", "start", "goal", "bounds"}


class _Reader:
    def __init__(self, source: str) -> None:
        self.source = source

    def error(self, key: str, message: str) -> ScenarioError:
        return ScenarioError(f"{self.source}: {key} {message}")

    def mapping(
        self, value, key: str, required: set[str], optional: set[str] = frozenset()
    ) -> dict:
        if not isinstance(value, dict):
            raise self.error(
                key, f"must be a mapping with keys {sorted(required | optional)}, got {value!r}"
            )
        for k in sorted(required - value.keys()):
            raise self.error(f"{key}.{k}", "is missing")
        for k in sorted(value.keys() - required - optional):
            raise self.error(
                f"{key}.{k}", f"is not a known key; expected one of {sorted(required | optional)}"
            )
        return value

    def number(self, value, key: str, positive: bool = False) -> float:
        if (
            isinstance(value, bool)
            or not isinstance(value, (int, float))
            or not math.isfinite(value)
        ):
            raise self.error(key, f"must be a finite number, got {value!r}")
        if positive and value <= 0:
            raise self.error(key, f"must be > 0, got {value!r}")
        return float(value)

    def string(self, value, key: str) -> str:
        if not isinstance(value, str) or not value.strip():
            raise self.error(key, f"must be a non-empty string, got {value!r}")
        return value


def load_scenario(path: str | Path) -> Scenario:
    """Read and validate a scenario file (robot registered, start/goal free and in bounds)."""
    path = Path(path)
    source = str(path)
    try:
        raw = yaml.safe_load(path.read_text())
    except FileNotFoundError:
        raise ScenarioError(f"{source}: no such scenario file") from None
    except yaml.YAMLError as exc:
        raise ScenarioError(f"{source}: not valid YAML ({str(exc).splitlines()[0]})") from None
    return scenario_from_dict(raw, source, base_dir=path.parent)


def scenario_from_dict(raw, source: str = "<scenario>", base_dir: Path | None = None) -> Scenario:
    r = _Reader(source)
    if not isinstance(raw, dict):
        raise ScenarioError(
            f"{source}: expected a mapping at the top level, got {type(raw).__name__}"
        )
    for k in sorted(REQUIRED - raw.keys()):
        raise r.error(k, "is missing")
    for k in sorted(raw.keys() - TOP_KEYS):
        raise r.error(k, f"is not a known key; expected one of {sorted(TOP_KEYS)}")
    name = r.string(raw["name"], "name")
    robot = r.string(raw["robot"], "robot")
    if robot not in ROBOTS:
        raise r.error(
            "robot", f"{robot!r} is not a registered robot; expected one of {sorted(ROBOTS)}"
        )
    library = None
    if raw.get("library") is not None:
        library = Path(r.string(raw["library"], "library"))
        if not library.is_absolute() and base_dir is not None:
            library = base_dir / library
    s = r.mapping(raw["start"], "start", {"x", "y", "theta"})
    start = SE2(
        r.number(s["x"], "start.x"),
        r.number(s["y"], "start.y"),
        r.number(s["theta"], "start.theta"),
    )
    g = r.mapping(raw["goal"], "goal", {"x", "y", "radius"})
    goal = Goal(
        r.number(g["x"], "goal.x"),
        r.number(g["y"], "goal.y"),
        r.number(g["radius"], "goal.radius", True),
    )
    b = r.mapping(raw["bounds"], "bounds", {"xmin", "xmax", "ymin", "ymax"})
    bounds = Bounds(*(r.number(b[k], f"bounds.{k}") for k in ("xmin", "xmax", "ymin", "ymax")))
    if bounds.xmin >= bounds.xmax or bounds.ymin >= bounds.ymax:
        raise r.error("bounds", f"must have xmin < xmax and ymin < ymax, got {b}")
    obstacles_raw = raw.get("obstacles") or []
    if not isinstance(obstacles_raw, list):
        raise r.error("obstacles", f"must be a list, got {obstacles_raw!r}")
    obstacles = []
    for i, o in enumerate(obstacles_raw):
        key = f"obstacles[{i}]"
        r.mapping(o, key, {"type", "x", "y", "radius", "height"})
        if o["type"] != "cylinder":
            raise r.error(f"{key}.type", f"must be 'cylinder', got {o['type']!r}")
        obstacles.append(
            Cylinder(
                r.number(o["x"], f"{key}.x"),
                r.number(o["y"], f"{key}.y"),
                r.number(o["radius"], f"{key}.radius", True),
                r.number(o["height"], f"{key}.height", True),
            )
        )
    planner_name, time_limit = None, None
    if raw.get("planner") is not None:
        p = r.mapping(raw["planner"], "planner", set(), {"name", "time_limit_s"})
        if "name" in p:
            planner_name = r.string(p["name"], "planner.name")
        if "time_limit_s" in p:
            time_limit = r.number(p["time_limit_s"], "planner.time_limit_s", True)
    seed = raw.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise r.error("seed", f"must be a non-negative integer, got {seed!r}")
    scenario = Scenario(
        name,
        robot,
        library,
        start,
        goal,
        bounds,
        tuple(obstacles),
        planner_name,
        time_limit,
        seed,
        source,
    )
    _check_geometry(scenario, r)
    return scenario


def _check_geometry(sc: Scenario, r: _Reader) -> None:
    footprint = ROBOTS[sc.robot].footprint_radius_m
    if not sc.bounds.contains(sc.start.x, sc.start.y):
        raise r.error("start", f"({sc.start.x:g}, {sc.start.y:g}) lies outside the bounds")
    if not sc.bounds.contains(sc.goal.x, sc.goal.y):
        raise r.error("goal", f"({sc.goal.x:g}, {sc.goal.y:g}) lies outside the bounds")
    for i, c in enumerate(sc.obstacles):
        if c.clearance_m(sc.start.x, sc.start.y) < footprint:
            raise r.error(
                "start",
                f"lies inside obstacles[{i}] (within the robot's footprint radius {footprint} m)",
            )
        if c.clearance_m(sc.goal.x, sc.goal.y) < 0:
            raise r.error("goal", f"lies inside obstacles[{i}]")
