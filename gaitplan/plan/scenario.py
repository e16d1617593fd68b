"""Planning problems as YAML files (keys in the README's Scenarios section), validated on load.

Errors name the file and the key: ``scenarios/x.yaml: goal.radius must be > 0, got -1``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, StringConstraints, field_validator, model_validator

from gaitplan.errors import InputError, ScenarioError
from gaitplan.files import load_yaml, short
from gaitplan.geometry import SE2
from gaitplan.robots import get_robot, is_robot_path, robot_names
from gaitplan.validation import FileModel, validate
from gaitplan.worlds import EARTH, World, load_world, world_from_dict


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
    """A planning problem: robot, library, start pose (m, rad), goal disc (m), bounds (m),
    cylinder obstacles (m), planner defaults and seed; `source` names its file in errors."""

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
    world: World = EARTH  # gravity, floor friction, terrain (the `world:` key; default Earth)


MAX_COORDINATE_M = 1e4  # scenarios are robot-scale; beyond this a typo is likelier than a map
MAX_OBSTACLES = 2000  # each is a MuJoCo geom of the planning world (the hard scenarios: <= 48)


Coordinate = Annotated[float, Field(ge=-MAX_COORDINATE_M, le=MAX_COORDINATE_M)]
Length = Annotated[float, Field(gt=0, le=MAX_COORDINATE_M)]


class _Pose(FileModel):
    x: Coordinate
    y: Coordinate
    theta: Annotated[float, Field(ge=-1e3, le=1e3)]


class _Goal(FileModel):
    x: Coordinate
    y: Coordinate
    radius: Length


class _Bounds(FileModel):
    xmin: Coordinate
    xmax: Coordinate
    ymin: Coordinate
    ymax: Coordinate

    @model_validator(mode="after")
    def _ordered(self) -> _Bounds:
        if self.xmin >= self.xmax or self.ymin >= self.ymax:
            raise ValueError(
                f"must have xmin < xmax and ymin < ymax, got x [{self.xmin:g}, {self.xmax:g}], "
                f"y [{self.ymin:g}, {self.ymax:g}]"
            )
        return self


class _Cylinder(FileModel):
    type: Literal["cylinder"]
    x: Coordinate
    y: Coordinate
    radius: Length
    height: Length


class _Planner(FileModel):
    name: Annotated[str, StringConstraints(min_length=1, max_length=64)] | None = None
    time_limit_s: Annotated[float, Field(gt=0, le=1e6)] | None = None


class _ScenarioFile(FileModel):
    name: Annotated[str, StringConstraints(min_length=1, max_length=100)]
    robot: Annotated[str, StringConstraints(min_length=1, max_length=200)]
    library: Annotated[str, StringConstraints(min_length=1, max_length=4096)] | None = None
    start: _Pose
    goal: _Goal
    bounds: _Bounds
    obstacles: Annotated[list[_Cylinder], Field(max_length=MAX_OBSTACLES)] | None = None
    planner: _Planner | None = None
    seed: Annotated[int, Field(ge=0, lt=2**63)] = 0
    # a preset (earth, moon, mars), a world YAML file (relative to the scenario) or its mapping
    world: Annotated[str, StringConstraints(min_length=1, max_length=4096)] | dict | None = None

    @field_validator("name", "robot")
    @classmethod
    def _printable(cls, value: str) -> str:
        if not value.strip() or not value.isprintable():
            raise ValueError(f"must be a non-empty line of printable text, got {short(value)}")
        return value

    @field_validator("name")
    @classmethod
    def _folder_name(cls, value: str) -> str:
        if "/" in value or "\\" in value or value.startswith("."):
            raise ValueError(
                f"names the run folder: no / or \\ and no leading dot, got {short(value)}"
            )
        return value


def load_scenario(path: str | Path) -> Scenario:
    """Read and validate a scenario file (robot registered, start/goal free and in bounds)."""
    raw = load_yaml(path, error=ScenarioError)
    return scenario_from_dict(raw, str(path), base_dir=Path(path).parent)


def scenario_from_dict(raw, source: str = "<scenario>", base_dir: Path | None = None) -> Scenario:
    """Validate a parsed scenario (see the README's Scenarios section for the keys)."""
    f = validate(_ScenarioFile, raw, source, ScenarioError)
    if not is_robot_path(f.robot) and f.robot not in robot_names():
        raise ScenarioError(
            f"{source}: robot {f.robot!r} is not a registered robot; expected one of "
            f"{', '.join(robot_names())} or a robot file's path (robot: path/to/robot.yaml, "
            f"relative to the scenario)"
        )
    try:  # a registered name, or a robot file's path relative to the scenario
        robot = get_robot(f.robot, base_dir=base_dir).name
    except InputError as exc:
        raise ScenarioError(f"{source}: robot: {exc}") from None
    library = None
    if f.library is not None:
        library = Path(f.library)
        if not library.is_absolute() and base_dir is not None:
            library = base_dir / library
    planner = f.planner or _Planner()
    world = _scenario_world(f.world, source, base_dir)
    scenario = Scenario(
        name=f.name,
        robot=robot,
        library_path=library,
        start=SE2(f.start.x, f.start.y, f.start.theta),
        goal=Goal(f.goal.x, f.goal.y, f.goal.radius),
        bounds=Bounds(f.bounds.xmin, f.bounds.xmax, f.bounds.ymin, f.bounds.ymax),
        obstacles=tuple(Cylinder(o.x, o.y, o.radius, o.height) for o in f.obstacles or ()),
        planner_name=planner.name,
        time_limit_s=planner.time_limit_s,
        seed=f.seed,
        source=source,
        world=world,
    )
    _check_geometry(scenario)
    return scenario


def _scenario_world(value: str | dict | None, source: str, base_dir: Path | None) -> World:
    """The scenario's `world:` value as a World; ScenarioError naming the key."""
    try:
        if value is None:
            return EARTH
        if isinstance(value, dict):
            return world_from_dict(value, f"{source}: world")
        path = Path(value)
        if path.suffix not in (".yaml", ".yml") or base_dir is None or path.is_absolute():
            return load_world(value)
        return load_world(base_dir / path)
    except InputError as exc:
        raise ScenarioError(f"{source}: world: {exc}") from None


def _check_geometry(sc: Scenario) -> None:
    footprint = get_robot(sc.robot).footprint_radius_m
    if not sc.bounds.contains(sc.start.x, sc.start.y):
        raise _geometry_error(
            sc, "start", f"({sc.start.x:g}, {sc.start.y:g}) lies outside the bounds"
        )
    if not sc.bounds.contains(sc.goal.x, sc.goal.y):
        raise _geometry_error(sc, "goal", f"({sc.goal.x:g}, {sc.goal.y:g}) lies outside the bounds")
    for i, c in enumerate(sc.obstacles):
        if c.clearance_m(sc.start.x, sc.start.y) < footprint:
            raise _geometry_error(
                sc,
                "start",
                f"lies inside obstacles[{i}] (within the robot's footprint radius {footprint} m)",
            )
        if c.clearance_m(sc.goal.x, sc.goal.y) < 0:
            raise _geometry_error(sc, "goal", f"lies inside obstacles[{i}]")


def _geometry_error(sc: Scenario, key: str, message: str) -> ScenarioError:
    return ScenarioError(f"{sc.source}: {key} {message}")
