"""Robots: every robot is a robot definition file (`file.py`) read into a `RobotSpec`.

Three sources, in the order `get_robot` looks: the built-in files shipped in this package
(snake7, superball; each read, its MJCF compiled, when first asked for), robots registered by installed packages in the entry-point group
``gaitplan.robots`` (the entry point's object is a `RobotSpec`, a robot file's path, or a callable
returning either), any robot file named by its path (``--robot scenarios/ant/robot.yaml``), and the robot files
shipped in the checkout (``scenarios/*/robot.yaml``, `shipped.py`) by their name (``--robot ant``).
A file robot is registered under its name once read, so a library that names it resolves.
"""

from __future__ import annotations

import os
from functools import cache
from importlib.metadata import entry_points
from pathlib import Path

from gaitplan.errors import InputError
from gaitplan.mujoco_version import check_mujoco_version
from gaitplan.robots.file import load_robot_file
from gaitplan.robots.shipped import POINT_AT_FILE, shipped_path, shipped_robot_files
from gaitplan.robots.spec import ParamSpec, RobotSpec, StabilitySpec

ROBOT_ENTRY_POINT_GROUP = "gaitplan.robots"
BUILT_IN_FILES = ("snake7.yaml", "superball.yaml")
_HERE = Path(__file__).parent

BUILT_IN = {Path(f).stem: _HERE / f for f in BUILT_IN_FILES}  # a built-in's name: its file's

ROBOTS: dict[str, RobotSpec] = {}  # every robot read so far, by name (a built-in when first asked)


def _built_in(name: str) -> RobotSpec | None:
    """The built-in robot `name`, read (and its MJCF compiled) the first time it is asked for;
    None if no built-in robot has that name."""
    if name not in BUILT_IN:
        return None
    if name not in ROBOTS:
        spec = load_robot_file(BUILT_IN[name], source="built-in")
        if spec.name != name:
            raise InputError(f"{BUILT_IN[name]}: name must be {name!r}, its file's stem")
        ROBOTS[name] = spec
    return ROBOTS[name]


def is_robot_path(ref: str) -> bool:
    """Whether `--robot` / a scenario's `robot:` names a file rather than a registered robot."""
    return ref.endswith((".yaml", ".yml")) or os.sep in ref or "/" in ref


def _register(spec: RobotSpec, where: str) -> RobotSpec:
    known = ROBOTS.get(spec.name) or _built_in(spec.name)
    if known is not None and known.definition_file != spec.definition_file:
        raise InputError(
            f"{where}: robot name {spec.name!r} is taken by the {known.source} robot "
            f"from {known.definition_file}; give the robot another name"
        )
    ROBOTS[spec.name] = spec
    return spec


@cache
def load_plugins() -> tuple[str, ...]:
    """Register the robots of the ``gaitplan.robots`` entry points (once); their names."""
    names = []
    for ep in entry_points(group=ROBOT_ENTRY_POINT_GROUP):
        where = f"robot plugin {ep.name} ({ep.value})"
        try:
            obj = ep.load()
            obj = obj() if callable(obj) and not isinstance(obj, RobotSpec) else obj
        except Exception as exc:
            raise InputError(f"{where} does not load: {exc}") from None
        if isinstance(obj, str | os.PathLike):
            obj = load_robot_file(obj, source="plugin")
        if not isinstance(obj, RobotSpec):
            raise InputError(
                f"{where}: expected a RobotSpec or a robot file path, got {type(obj).__name__}"
            )
        names.append(_register(obj, where).name)
    return tuple(names)


def all_robots() -> dict[str, RobotSpec]:
    """Every registered robot (built-in, plugin, shipped files that load, files read so far)."""
    for name in BUILT_IN:
        _built_in(name)
    load_plugins()
    load_shipped()
    return dict(ROBOTS)


def load_shipped() -> dict[str, str]:
    """Register every shipped robot file that loads; name -> the error of each that does not
    (e.g. the Ant without Gymnasium installed)."""
    errors = {}
    for name, path in shipped_robot_files().items():
        if name not in ROBOTS:
            try:
                get_robot(str(path))
            except InputError as exc:
                errors[name] = str(exc)
    return errors


def robot_names() -> list[str]:
    """Every name `get_robot` resolves without a path: registered, plugin and shipped robots."""
    load_plugins()
    return sorted(set(ROBOTS) | set(BUILT_IN) | set(shipped_robot_files()))


def get_robot(ref: str, base_dir: str | Path | None = None) -> RobotSpec:
    """The robot `ref` names: a registered name, or a robot file's path (relative to `base_dir`,
    default the working directory); InputError naming the choices otherwise."""
    check_mujoco_version()  # once per process: a MuJoCo the shipped numbers were not made with
    if ref in ROBOTS:
        return ROBOTS[ref]
    if ref in BUILT_IN:
        return _built_in(ref)
    if is_robot_path(ref):
        path = Path(ref)
        if base_dir is not None and not path.is_absolute():
            path = Path(base_dir) / path
        resolved = os.path.abspath(path)  # no file system access: the reader reports problems
        for spec in ROBOTS.values():
            if spec.definition_file == resolved:
                return spec
        return _register(load_robot_file(path), ref)
    load_plugins()
    if ref in ROBOTS:
        return ROBOTS[ref]
    shipped = shipped_path(ref)
    if shipped is not None:
        return get_robot(str(shipped))
    raise InputError(
        f"unknown robot {ref!r}; expected one of {', '.join(robot_names())} {POINT_AT_FILE}"
    )


__all__ = [
    "BUILT_IN",
    "ROBOTS",
    "ROBOT_ENTRY_POINT_GROUP",
    "ParamSpec",
    "RobotSpec",
    "StabilitySpec",
    "all_robots",
    "get_robot",
    "is_robot_path",
    "load_plugins",
    "load_shipped",
    "robot_names",
]
