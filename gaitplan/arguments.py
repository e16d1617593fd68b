"""The Python API's checks at the door: each public function of `gaitplan.api` calls its
``check_<name>`` first, with one line, so a wrong type or value raises `InputError` naming the
argument (``robot must be a robot's name, a robot file's path or a RobotSpec, got int``) before
any work starts, never a raw TypeError from deep inside. The numbers' ranges are in
`gaitplan.checks`; here are the types, and the files a call reads (`input_files`), which no
output of the same call may replace.
"""

from __future__ import annotations

import math
import numbers
import os
import re
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path

import numpy as np

from gaitplan import checks
from gaitplan.errors import InputError
from gaitplan.files import check_output_path, note_input, short

__all__ = [
    "MAX_ROWS_PER_CHUNK",
    "OUTPUT_FILES",
    "build_inputs",
    "check_library_rewrite",
    "check_benchmark",
    "check_build_library",
    "check_compare_methods",
    "check_evaluate_gait",
    "check_evaluate_gaits",
    "check_library_frame",
    "check_load_robot",
    "check_make_scenario",
    "check_outputs",
    "check_sample",
    "check_solve",
    "check_write_recording",
    "input_files",
    "robot_files",
    "robot_in_world",
]

MAX_ROWS_PER_CHUNK = 64  # evaluate_gaits simulates this many rows at once (bounded memory)


def _fail(parameter: str, expected: str, value: object) -> InputError:
    """`parameter` may name a part (``start items``, ``params['nu']``); the error names the
    argument (``start``, ``params``)."""
    shown = type(value).__name__ if not isinstance(value, str | int | float) else short(value)
    argument = re.match(r"\w+", parameter).group()
    return InputError(f"{parameter} must be {expected}, got {shown}", parameter=argument)


def _is_path(value: object) -> bool:
    return isinstance(value, str | os.PathLike) and not isinstance(value, bytes)


def path(value: object, parameter: str, *, optional: bool = False) -> None:
    """A file or folder path: a non-empty str or os.PathLike (None if `optional`)."""
    if value is None and optional:
        return
    if not _is_path(value) or os.fspath(value) == "":
        raise _fail(parameter, "a path (a non-empty str or pathlib.Path)", value)


def robot(value: object, parameter: str = "robot", *, optional: bool = False) -> None:
    """A robot: a registered name, a robot file's path or a `RobotSpec`."""
    from gaitplan.robots.spec import RobotSpec

    if (value is None and optional) or isinstance(value, RobotSpec):
        return
    if not _is_path(value) or os.fspath(value) == "":
        raise _fail(parameter, "a robot's name, a robot file's path or a RobotSpec", value)


def world(value: object, parameter: str = "world") -> None:
    """A world: None (Earth), a preset name, a world file's path or a `World`."""
    from gaitplan.worlds import World

    if value is not None and not isinstance(value, World) and not _is_path(value):
        raise _fail(parameter, "a preset name, a world file's path or a World", value)


def callback(value: object, parameter: str) -> None:
    """None or a callable (a progress callback)."""
    if value is not None and not callable(value):
        raise _fail(parameter, "a callable or None", value)


def flag(value: object, parameter: str) -> None:
    if not isinstance(value, bool):
        raise _fail(parameter, "True or False", value)


def text(value: object, parameter: str, *, optional: bool = False) -> None:
    if (value is None and optional) or (isinstance(value, str) and value):
        return
    raise _fail(parameter, "a non-empty string", value)


def library(value: object, parameter: str = "library") -> None:
    """A gait library: a `GaitLibrary` or a library file's path."""
    from gaitplan.library.format import GaitLibrary

    if not isinstance(value, GaitLibrary) and (not _is_path(value) or os.fspath(value) == ""):
        raise _fail(parameter, "a GaitLibrary or a library file's path", value)


def _real(value: object) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


def numbers_of(value: object, parameter: str, size: int | None = None) -> None:
    """A sequence of finite real numbers (of `size` items when given)."""
    if isinstance(value, str | bytes | Mapping) or not isinstance(value, Sequence | np.ndarray):
        raise _fail(parameter, "a sequence of numbers", value)
    items = (
        list(np.asarray(value, dtype=object).ravel()) if isinstance(value, np.ndarray) else value
    )
    if size is not None and len(items) != size:
        raise InputError(
            f"{parameter} must have {size} numbers, got {len(items)}",
            parameter=re.match(r"\w+", parameter).group(),
        )
    for item in items:
        if not _real(item) or not math.isfinite(float(item)):
            raise _fail(f"{parameter} items", "finite numbers", item)


def params(value: object, parameter: str = "params") -> None:
    """A gait's parameters: None, a mapping of names to numbers or a sequence of numbers."""
    if value is None:
        return
    if isinstance(value, Mapping):
        for name, number in value.items():
            if not isinstance(name, str):
                raise _fail(f"{parameter} names", "strings", name)
            if not _real(number) or not math.isfinite(float(number)):
                raise _fail(f"{parameter}[{name!r}]", "a finite number", number)
        return
    numbers_of(value, parameter)


# ---------------------------------------------------------------- the files a call reads


def robot_files(spec) -> list[Path]:
    """A robot's files: its robot file, its MJCF and every file the MJCF includes or loads;
    each is noted as an input of the running command (`gaitplan.files.note_input`)."""
    from gaitplan.robots.edits import mjcf_files

    files = [Path(spec.definition_file)] if spec.definition_file else []
    for file in files:
        note_input(file)
    return files + mjcf_files(spec.mjcf_path())


def input_files(*values: object) -> list[Path]:
    """The existing files among `values` (paths, `RobotSpec`s, `Scenario`s, or None): what a
    call reads, which none of its outputs may replace."""
    from gaitplan.plan.scenario import Scenario
    from gaitplan.robots.spec import RobotSpec

    found: list[Path] = []
    for value in values:
        if isinstance(value, RobotSpec):
            found += robot_files(value)
        elif isinstance(value, Scenario):
            found += input_files(value.source, value.library_path, _scenario_robot(value))
        elif _is_path(value) and os.fspath(value) and Path(value).is_file():
            found.append(Path(value))
    return found


def _scenario_robot(scenario):
    from gaitplan.robots import get_robot

    base = Path(scenario.source).parent if Path(scenario.source).is_file() else None
    return get_robot(scenario.robot, base)


def robot_in_world(spec, world_) -> None:
    """InputError, in this process and before any worker starts, if the robot's model does not
    compile in `world_` (a friction or terrain world needs the MJCF's ``floor`` geom)."""
    if world_ is not None and not world_.is_default:
        spec.load_model(world_)


OUTPUT_FILES = {  # the files each command writes in its output folder
    "sample": ("run.json", "samples.csv", "summary.json", "summary.md", "scatter.png"),
    "compare": ("best_per_bin.csv", "compare.png", "summary.md"),
    "benchmark": ("results.csv", "table.md", "benchmark.db"),
}


def check_outputs(folder: str | Path, command: str, inputs: Iterable[object] = ()) -> None:
    """Each file `command` writes in output folder `folder`: not a FIFO, device, folder or
    one of `inputs` (checked before any work, so a bad folder costs nothing)."""
    files = input_files(*inputs)
    for name in OUTPUT_FILES[command]:
        check_output_path(Path(folder) / name, inputs=files, flag="out")


def build_inputs(spec, world_, run_dir) -> list[Path]:
    """What a new build's library may not replace: the robot's files, the world file and the
    run directory's own files (its store, lock and best-per-bin series)."""
    from gaitplan.learn.loop import SERIES_FILE
    from gaitplan.learn.store import DB_NAME, LOCK_NAME

    members = [DB_NAME, f"{DB_NAME}-wal", f"{DB_NAME}-shm", LOCK_NAME, SERIES_FILE]
    run = [] if run_dir is None else [Path(run_dir) / m for m in members]
    return [*input_files(spec, world_), *run]


# ---------------------------------------------------------------- one per public function


def check_load_robot(robot_: object) -> None:
    robot(robot_)


def check_evaluate_gait(robot_: object, params_: object, seed: object, world_: object) -> None:
    robot(robot_)
    params(params_)
    checks.seed(seed)
    world(world_)


def check_evaluate_gaits(robot_: object, params_: object, seeds: object, world_: object) -> None:
    robot(robot_)
    if isinstance(params_, str | bytes | Mapping) or not isinstance(params_, Sequence | np.ndarray):
        raise _fail("params", "an array of shape (n, n_params)", params_)
    try:
        rows = len(np.asarray(params_, dtype=float).reshape(len(params_), -1))
    except (TypeError, ValueError):
        raise _fail("params", "an array of numbers of shape (n, n_params)", params_) from None
    if not 1 <= rows <= checks.MAX_BUDGET:
        raise InputError(
            f"params must have 1 to {checks.MAX_BUDGET} rows, got {rows}", parameter="params"
        )
    if isinstance(seeds, str | bytes) or not isinstance(seeds, Sequence | np.ndarray):
        raise _fail("seeds", "a sequence of integer seeds, one per row", seeds)
    for s in seeds:
        checks.seed(int(s) if isinstance(s, np.integer) else s, "seeds")
    world(world_)


def check_sample(robot_, out_dir, progress, world_) -> None:
    robot(robot_)
    path(out_dir, "out_dir")
    callback(progress, "progress")
    world(world_)


def check_build_library(
    robot_, method, run_dir, out, resume, progress, switch_progress, world_, switches,
    method_options=None,
) -> None:  # fmt: skip
    robot(robot_, optional=True)
    text(method, "method", optional=True)
    for value, name in ((run_dir, "run_dir"), (out, "out"), (resume, "resume")):
        path(value, name, optional=True)
    callback(progress, "progress")
    callback(switch_progress, "switch_progress")
    world(world_)
    flag(switches, "switches")
    if method_options is not None:
        params(method_options, "method_options")
        if not isinstance(method_options, Mapping):
            raise _fail("method_options", "a mapping of option names to numbers", method_options)


def check_library_rewrite(library_, out, robot_, progress) -> None:
    library(library_)
    path(out, "out", optional=True)
    robot(robot_, optional=True)
    callback(progress, "progress")


def check_library_frame(library_) -> None:
    library(library_)


def check_export_mprim(library_, out) -> None:
    path(library_, "library")
    path(out, "out")


def check_library_text(library_, robot_) -> None:
    path(library_, "library")
    robot(robot_, optional=True)


def check_list_robots(files, on_skipped=None) -> None:
    if isinstance(files, str | bytes) or not isinstance(files, list | tuple):
        raise InputError(
            f"files must be a list or tuple of robot files, got {short(files)}", "files"
        )
    for file in files:
        path(file, "files")
    callback(on_skipped, "on_skipped")


def check_evaluate_text(robot_, params_, seed, world_, as_json) -> None:
    check_evaluate_gait(robot_, params_, seed, world_)
    flag(as_json, "as_json")


def check_view(path_) -> None:
    path(path_, "path")


def check_make_scenario(name, robot_, start, goal, bounds, obstacles, library_, seed) -> None:
    text(name, "name")
    text(robot_, "robot")
    numbers_of(start, "start", 3)
    numbers_of(goal, "goal", 3)
    numbers_of(bounds, "bounds", 4)
    if isinstance(obstacles, str | bytes) or not isinstance(obstacles, Sequence):
        raise _fail("obstacles", "a sequence of (x, y, radius, height) cylinders", obstacles)
    from gaitplan.plan.scenario import MAX_OBSTACLES

    if len(obstacles) > MAX_OBSTACLES:
        raise InputError(
            f"obstacles must have at most {MAX_OBSTACLES} cylinders, got {len(obstacles)}",
            parameter="obstacles",
        )
    for i, o in enumerate(obstacles):
        numbers_of(o, f"obstacles[{i}]", 4)
    path(library_, "library", optional=True)
    checks.seed(seed)


def check_solve(scenario, library_, progress, record=None, spawn=False) -> None:
    from gaitplan.plan.scenario import Scenario

    if not isinstance(scenario, Scenario):
        path(scenario, "scenario")
    path(library_, "library", optional=True)
    callback(progress, "progress")
    path(record, "record", optional=True)
    flag(spawn, "spawn")


def check_write_recording(solution, path_) -> None:
    from gaitplan.plan.solve import Solution

    if not isinstance(solution, Solution):
        raise _fail("solution", "a Solution (from gaitplan.api.solve)", solution)
    path(path_, "path")


def check_compare_methods(robot_, out_dir, progress, world_) -> None:
    robot(robot_)
    path(out_dir, "out_dir")
    callback(progress, "progress")
    world(world_)


def check_benchmark(scenarios, out_dir, on_done, world_) -> None:
    if isinstance(scenarios, str | bytes | os.PathLike) or not isinstance(scenarios, Sequence):
        raise _fail("scenarios", "a sequence of scenario files", scenarios)
    for i, s in enumerate(scenarios):
        path(s, f"scenarios[{i}]")
    path(out_dir, "out_dir")
    callback(on_done, "on_done")
    world(world_)
