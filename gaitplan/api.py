"""The public Python API: what every `gaitplan` command does, as functions (the CLI is their shell).

Every function checks its arguments before any work starts and raises the project's typed errors
(`InputError`, `ScenarioError`, `LibraryFormatError`, …) with the same one-line messages the CLI
prints; a wrong type is an `InputError` naming the argument (`gaitplan.arguments`), and no
output replaces a file the call reads. Imports of the heavy stages happen inside the functions, so ``import gaitplan`` stays fast.
"""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from gaitplan import arguments, checks
from gaitplan.errors import InputError
from gaitplan.files import check_output_path

if TYPE_CHECKING:
    import pandas

    from gaitplan.bench.library_score import LibraryScore, ScenarioScore
    from gaitplan.evaluate.outcome import GaitOutcome
    from gaitplan.learn.loop import BuildReport
    from gaitplan.library.archive import GaitArchive
    from gaitplan.library.format import GaitLibrary
    from gaitplan.library.lattice import LatticeFile
    from gaitplan.library.mprim import MprimFile
    from gaitplan.plan.scenario import Scenario
    from gaitplan.plan.solve import Solution
    from gaitplan.robots.spec import RobotSpec
    from gaitplan.worlds import World

__all__ = [
    "add_short_primitives",
    "add_switches",
    "benchmark",
    "build_library",
    "compare_methods",
    "evaluate_gait",
    "evaluate_gaits",
    "export_archive",
    "export_mprim",
    "library_text",
    "list_robots",
    "export_lattice",
    "library_frame",
    "load_robot",
    "make_scenario",
    "robustness",
    "sample",
    "score_library",
    "solve",
    "view",
    "write_recording",
]

DEFAULT_ROBOT = "snake7"  # what a new build learns when no robot is given
BuildProgress = Callable[[int, int, float, list], None]
SwitchProgress = Callable[[int, int], None]


def load_robot(robot: str | RobotSpec) -> RobotSpec:
    """A registered robot by name (e.g. ``"snake7"``), or a `RobotSpec` as given."""
    from gaitplan.robots import get_robot
    from gaitplan.robots.spec import RobotSpec

    arguments.check_load_robot(robot)
    spec = robot if isinstance(robot, RobotSpec) else get_robot(str(robot))
    arguments.robot_files(spec)  # inputs of the running command: no output may replace them
    return spec


def evaluate_gait(
    robot: str | RobotSpec,
    params: Sequence[float] | dict[str, float] | None = None,
    *,
    seed: int = 0,
    world: str | Path | World | None = None,
) -> GaitOutcome:
    """Simulate one gait (settle, then measure) and return its steady-state outcome.

    `params` is a full vector ``(n_params,)`` in the robot's units, or a mapping of overrides of
    its defaults (``{"nu": 1.2}``), or None for the default gait. The outcome has the forward
    velocity (m/s), yaw rate (°/s), stability, bin and expected SE(2) transition per primitive.
    `world` (a preset, a world file or a `World`; default Earth) is where it is simulated.
    """
    arguments.check_evaluate_gait(robot, params, seed, world)
    spec = load_robot(robot)
    return evaluate_gaits(spec, np.atleast_2d(_params(spec, params)), [seed], world=world)[0]


def evaluate_text(
    robot: str | RobotSpec,
    params: Sequence[float] | dict[str, float] | None = None,
    *,
    seed: int = 0,
    world: str | Path | World | None = None,
    as_json: bool = False,
) -> str:
    """`evaluate_gait`'s outcome as `gaitplan evaluate` prints it: the gait by parameter name,
    its velocity, yaw rate, stability and expected motion per primitive (or one JSON object
    with every parameter evaluated and the seed)."""
    from gaitplan.evaluate.report import outcome_json, outcome_text

    arguments.check_evaluate_text(robot, params, seed, world, as_json)
    outcome = evaluate_gait(robot, params, seed=seed, world=world)
    spec = load_robot(robot)
    return json.dumps(outcome_json(spec, outcome)) if as_json else outcome_text(spec, outcome)


def evaluate_gaits(
    robot: str | RobotSpec,
    params: np.ndarray,
    seeds: Sequence[int],
    *,
    world: str | Path | World | None = None,
) -> list[GaitOutcome]:
    """Outcomes of many gaits at once: `params` ``(n, n_params)``, one seed per row (simulated
    64 rows at a time: memory stays bounded for any n)."""
    from gaitplan.evaluate import Evaluator
    from gaitplan.worlds import resolve_world

    arguments.check_evaluate_gaits(robot, params, seeds, world)
    spec = load_robot(robot)
    params = np.atleast_2d(np.asarray(params, dtype=float))
    if params.ndim != 2 or params.shape[1] != spec.n_params:
        raise InputError(
            f"params must have shape (n, {spec.n_params}) for {spec.name}, got {params.shape}",
            parameter="params",
        )
    seeds = [checks.seed(s) for s in seeds]
    if len(seeds) != len(params):
        raise InputError(f"seeds: need one per row ({len(params)}), got {len(seeds)}", "seeds")
    for row in params:
        spec.check_params(row, "params")
    evaluator, size = Evaluator(spec, world=resolve_world(world)), arguments.MAX_ROWS_PER_CHUNK
    return [
        outcome
        for k in range(0, len(params), size)
        for outcome in evaluator.evaluate_batch(params[k : k + size], seeds[k : k + size])
    ]


def _params(spec: RobotSpec, params) -> np.ndarray:
    if params is None:
        return np.asarray(spec.default_params, dtype=float)
    if isinstance(params, dict):
        return np.asarray(spec.params_from_mapping(params), dtype=float)
    return np.asarray(params, dtype=float)


def sample(
    robot: str | RobotSpec,
    n_samples: int,
    out_dir: str | Path,
    *,
    seed: int = 0,
    workers: int = 2,
    executor: str = "local",
    address: str | None = None,
    progress: Callable[[int, int], None] | None = None,
    world: str | Path | World | None = None,
) -> dict:
    """The sparsity study: `n_samples` uniform random gaits, resumable in `out_dir`, on `workers`
    workers of the `executor` (``local``, or ``ray`` at `address`; the same rows either way).

    Writes ``samples.csv``, ``summary.json``/``summary.md`` and ``scatter.png``; returns the
    summary (unstable share, count per bin).
    """
    from gaitplan.evaluate.sampling import run_sampling, write_report
    from gaitplan.workers import check_executor
    from gaitplan.worlds import resolve_world

    arguments.check_sample(robot, out_dir, progress, world)
    spec = load_robot(robot)
    simulated_in = resolve_world(world)
    arguments.robot_in_world(spec, simulated_in)
    checks.count(n_samples, "n", high=checks.MAX_BUDGET)
    checks.seed(seed)
    checks.count(workers, "workers", high=checks.MAX_WORKERS)
    check_executor(executor, address)
    out = _output_dir(out_dir, "out")
    arguments.check_outputs(out, "sample", [spec, world])
    run_sampling(
        spec, n_samples, seed, out, workers, progress=progress,
        executor=executor, address=address, world=simulated_in,
    )  # fmt: skip
    return write_report(spec, out)


def build_library(
    robot: str | RobotSpec | None = None,
    method: str | None = None,
    budget: int | None = None,
    *,
    seed: int | None = None,
    run_dir: str | Path | None = None,
    out: str | Path | None = None,
    resume: str | Path | None = None,
    workers: int | None = None,
    executor: str = "local",
    address: str | None = None,
    progress: BuildProgress | None = None,
    world: str | Path | World | None = None,
    switch_progress: SwitchProgress | None = None,
    switches: bool = True,
    method_options: Mapping[str, float] | None = None,
    archive_out: str | Path | None = None,
) -> BuildReport:
    """Build (or, with `resume`, continue) a gait library: one fastest stable gait per bin.

    A new build needs `method` (one of `gaitplan.learn.METHODS`) and `budget`
    (evaluations); its `robot` defaults to snake7 (a resumed run keeps its own). Every
    evaluation is stored in ``RUN_DIR/run.sqlite``, so a killed build resumes; a larger
    `budget` extends a finished one. A dead worker is replaced and its call
    replaced: `progress(done, budget, evals_per_s, best_m_s_per_bin)` is called as evaluations
    finish. Returns the report (library, paths, wall time, workers). `world` (a preset, a
    world file or a `World`; default Earth) is where the gaits are learned; the library records
    it, and a resumed run must be given its own world or none. `method_options` sets the
    method's own knobs by name (``{"kappa": 0.3}``; each method declares its own, listed by
    ``gaitplan build-library --help``); they are stored with the run, and a resumed run must be
    given its own or none. After the evaluations the
    library's gait-switch table is simulated (`add_switches`: primitives outside the budget,
    counted in ``library.switch.n_simulated``; `switch_progress(rows_done, rows)`) and the
    library is written as schema version 3 (pairs and the from-rest row); with `switches` False it stays schema version 1
    (`add_switches` adds the table later). With `archive_out` every evaluation of the run is
    also written there as the builder's archive (`export_archive`; checked before any work).
    """
    from gaitplan.worlds import resolve_world

    arguments.check_build_library(
        robot, method, run_dir, out, resume, progress, switch_progress, world, switches,
        method_options,
    )  # fmt: skip
    learned_in = None if world is None else resolve_world(world)  # fails fast, before imports
    from gaitplan.learn import BuildSession
    from gaitplan.workers import check_executor

    if workers is not None:
        checks.count(workers, "workers", high=checks.MAX_WORKERS)
    check_executor(executor, address)
    spec = None if robot is None else load_robot(robot)
    if resume is not None:
        if run_dir is not None or out is not None:
            raise InputError("resume continues a run in place; drop run_dir/out", "resume")
    else:
        if method is None or budget is None:
            raise InputError("method and budget are required (or resume RUN_DIR)", "method")
        if run_dir is not None and Path(run_dir).exists() and not Path(run_dir).is_dir():
            raise InputError(f"run_dir {run_dir}: exists and is not a directory", "run_dir")
        spec = spec or load_robot(DEFAULT_ROBOT)
        arguments.robot_in_world(spec, learned_in)
        if out is not None:
            check_output_path(out, inputs=arguments.build_inputs(spec, world, run_dir), flag="out")
    if archive_out is not None:
        arguments.path(archive_out, "archive_out")
        inputs = [*arguments.build_inputs(spec, world, run_dir or resume), out]
        check_output_path(archive_out, inputs=[i for i in inputs if i], flag="archive_out")
    session = BuildSession.open(
        run_dir if resume is None else resume, spec, method, budget, resume=resume is not None,
        seed=seed, out=out, options=method_options or None, workers=workers, executor=executor,
        address=address, world=learned_in,
    )  # fmt: skip
    with session:
        if archive_out is not None:  # the run's own library path, known once it is open
            check_output_path(archive_out, inputs=[session.settings.out], flag="archive_out")
        if progress is None:
            report = session.run()
        else:
            report = session.run(
                lambda done, rate, best: progress(done, session.budget, rate, best)
            )
        if archive_out is not None:
            from gaitplan.learn.run_archive import run_archive

            run_archive(session.store).save(archive_out)
        robot_spec = load_robot(session.settings.robot)
    if not switches:
        return report
    library = add_switches(
        report.library, report.out, robot=robot_spec, workers=report.n_workers,
        executor=executor, address=address, progress=switch_progress,
    )  # fmt: skip
    return dataclasses.replace(report, library=library)


def export_archive(run_dir: str | Path, out: str | Path) -> GaitArchive:
    """The builder's archive of the run in `run_dir` (every stored evaluation: CPG parameters,
    measured velocity and yaw rate, stability, expected motion per primitive), written to `out`
    (`gaitplan.library.archive`; atomically, never over the run's files or its library)."""
    from gaitplan.learn.run_archive import run_archive
    from gaitplan.learn.store import DB_NAME, RunStore

    arguments.path(run_dir, "run_dir")
    arguments.path(out, "out")
    if not (Path(run_dir) / DB_NAME).is_file():
        raise InputError(f"run_dir {run_dir}: no build run in it (no {DB_NAME})", "run_dir")
    run_files = arguments.build_inputs(None, None, run_dir)
    check_output_path(out, inputs=run_files, flag="out")
    store = RunStore.open(run_dir)
    try:
        meta = store.meta()
        inputs = [meta["out"], *arguments.input_files(load_robot(meta["robot"]))]
        check_output_path(out, inputs=inputs, flag="out")
        archive = run_archive(store)
    finally:
        store.close()
    archive.save(out)
    return archive


def add_switches(
    library: GaitLibrary | str | Path,
    out: str | Path | None = None,
    *,
    robot: str | RobotSpec | None = None,
    workers: int | None = None,
    executor: str = "local",
    address: str | None = None,
    progress: SwitchProgress | None = None,
    from_rest_only: bool = False,
) -> GaitLibrary:
    """`library` (a `GaitLibrary` or a version 1 to 4 file) with its gait-switch table: for
    every ordered pair of gaits (i → j), the expected SE(2) motion (mean, covariance) of gait
    j's first primitive right after gait i ran at steady state, and of each gait's first
    primitive from rest, simulated in the library's world with the evaluator's start policy
    (`gaitplan.library.switch`). Written to `out` (schema version 3, atomically; checked before
    any work) when given. `robot` pins the robot (a file
    robot's path for its libraries); the rows run on `workers` workers (default: one per core)
    of the `executor` (``local`` or ``ray`` at `address`); `progress(rows_done, rows)`. With
    `from_rest_only` a version-2 library keeps its pair table and gains only the from-rest row
    (n × 8 primitives)."""
    from gaitplan.library.switch import add_from_rest
    from gaitplan.library.switch import add_switches as with_switches

    library, spec = _library_to_rewrite(library, out, robot, workers, executor, address, progress)
    upgrade = add_from_rest if from_rest_only else with_switches
    upgraded = upgrade(
        library, spec, workers=workers, executor=executor, address=address, progress=progress
    )
    if out is not None:
        upgraded.save(out)
    return upgraded


def _library_to_rewrite(library, out, robot, workers, executor, address, progress):
    """The library a rewriting command reads (loaded when a path) and its pinned robot (or
    None), every argument checked before any work and `out` never one of its inputs."""
    from gaitplan.library import load_library
    from gaitplan.workers import check_executor

    arguments.check_library_rewrite(library, out, robot, progress)
    spec = None if robot is None else load_robot(robot)
    if workers is not None:
        checks.count(workers, "workers", high=checks.MAX_WORKERS)
    check_executor(executor, address)
    inputs = [library] if isinstance(library, str | Path) else []
    inputs += arguments.input_files(spec)
    if out is not None:
        check_output_path(out, inputs=inputs, flag="out")
    if isinstance(library, str | Path):
        library = load_library(library, spec)
    return library, spec


def add_short_primitives(
    library: GaitLibrary | str | Path,
    out: str | Path | None = None,
    *,
    durations_s: Sequence[float] | None = None,
    robot: str | RobotSpec | None = None,
    workers: int | None = None,
    executor: str = "local",
    address: str | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> GaitLibrary:
    """`library` (a `GaitLibrary` or a library file) with its short primitives: each gait's
    expected steady SE(2) motion (mean, covariance) over each of `durations_s` (default: the
    robot file's `short_primitive_durations_s`; each shorter than the library's primitive and a
    whole number of the rollouts' samples), measured as the evaluator measures its primitive
    (`gaitplan.library.short_primitives`), so that the A* runs each gait for any of them.
    Written to `out` (schema version 4, atomically; checked before any work) when given; its
    gaits and switch table are kept. `robot`, `workers`, `executor`, `address` and
    `progress(gaits_done, gaits)` as in `add_switches`."""
    from gaitplan.library.short_primitives import add_short_primitives as with_short

    library, spec = _library_to_rewrite(library, out, robot, workers, executor, address, progress)
    upgraded = with_short(
        library, durations_s, spec, workers=workers, executor=executor, address=address,
        progress=progress,
    )  # fmt: skip
    if out is not None:
        upgraded.save(out)
    return upgraded


def export_lattice(
    library: GaitLibrary | str | Path,
    out: str | Path,
    *,
    resolution_m: float = 0.05,
    n_angles: int = 16,
    robot: str | RobotSpec | None = None,
) -> LatticeFile:
    """`library` (a `GaitLibrary` or a library file) as a Nav2 Smac state-lattice control set
    (JSON) at `out` (written atomically; never the library; checked before any work): every
    gait from each of `n_angles` uniform headings on a `resolution_m` grid, snapped to the
    lattice as `export-mprim` snaps (`gaitplan.library.lattice` documents the format and where
    it is published). `robot` pins the robot (a file robot's path for its libraries)."""
    from gaitplan.library import load_library
    from gaitplan.library.lattice import write_lattice

    spec = None if robot is None else load_robot(robot)
    inputs = [library] if isinstance(library, str | Path) else []
    check_output_path(out, inputs=inputs, flag="out")
    if isinstance(library, str | Path):
        library = load_library(library, spec)
    return write_lattice(library, resolution_m, n_angles, out)


def export_mprim(
    library: str | Path, out: str | Path, *, resolution_m: float, n_angles: int
) -> MprimFile:
    """The library file `library` as an SBPL lattice motion-primitive file at `out` (never the
    library; every argument checked before anything is written): every gait from each of
    `n_angles` headings on a `resolution_m` grid (`gaitplan.library.mprim`)."""
    from gaitplan.library.mprim import export_mprim as export

    arguments.check_export_mprim(library, out)
    return export(library, resolution_m, n_angles, out)


def library_text(library: str | Path, *, robot: str | RobotSpec | None = None) -> str:
    """A library file as text: a header (robot, method, budget, world, schema) and a table of
    its gaits, one row per bin (`gaitplan show`); `robot` pins a file robot's."""
    from gaitplan.library import load_library
    from gaitplan.library.table import library_header, library_table

    arguments.check_library_text(library, robot)
    lib = load_library(library, spec=None if robot is None else load_robot(robot))
    return f"{library_header(lib, library)}\n{library_table(lib)}"


def list_robots(
    files: Sequence[str | Path] = (),
    on_skipped: Callable[[str, str], None] | None = None,
) -> list[RobotSpec]:
    """The robots of `files` (robot files, read and checked), or with none every robot gaitplan
    knows: built-in, plugins and the shipped robot files (`gaitplan robots`); a shipped file
    that does not load (the Ant without Gymnasium) is left out and `on_skipped(name, error)`
    told why."""
    from gaitplan.robots import all_robots, load_shipped

    arguments.check_list_robots(files, on_skipped)
    if files:
        return [load_robot(str(f)) for f in files]
    for name, error in load_shipped().items():
        if on_skipped is not None:
            on_skipped(name, error)
    return list(all_robots().values())


def view(path: str | Path) -> None:
    """Open a saved recording in the Rerun viewer shipped with rerun-sdk (localhost only)."""
    from gaitplan.viz import view as open_viewer

    arguments.check_view(path)
    open_viewer(path)


def library_frame(library: GaitLibrary | str | Path) -> pandas.DataFrame:
    """A library as a pandas DataFrame, one row per gait: bin, yaw range, velocity (m/s), yaw
    rate (°/s), expected transition (m, rad) and one column per CPG parameter (needs the
    ``gaitplan[frames]`` extra)."""
    from gaitplan.library import load_library

    arguments.check_library_frame(library)
    try:
        import pandas as pd
    except ImportError:
        raise InputError("library_frame needs pandas: pip install 'gaitplan[frames]'") from None
    lib = library if not isinstance(library, str | Path) else load_library(library)
    from gaitplan.robots.spec import cell_ranges

    rows = []
    for g in lib.gaits:
        t = g.transition
        (yaw_low, yaw_high), speed = cell_ranges(
            lib.bin_edges_deg_s, lib.speed_bin_edges_m_s, g.bin
        )
        rows.append(
            {
                "bin": g.bin,
                "yaw_low_deg_s": yaw_low,
                "yaw_high_deg_s": yaw_high,
                **(
                    {} if speed is None else {"speed_low_m_s": speed[0], "speed_high_m_s": speed[1]}
                ),
                "forward_velocity_m_s": g.forward_velocity_m_s,
                "yaw_rate_deg_s": g.yaw_rate_deg_s,
                "dx_m": t.dx_m,
                "dy_m": t.dy_m,
                "dtheta_rad": t.dtheta_rad,
                "n_evaluations": g.n_evaluations,
                **dict(zip(lib.param_names, g.params)),
            }
        )
    return pd.DataFrame(rows)


def make_scenario(
    *,
    name: str,
    robot: str,
    start: tuple[float, float, float],
    goal: tuple[float, float, float],
    bounds: tuple[float, float, float, float],
    obstacles: Sequence[tuple[float, float, float, float]] = (),
    library: str | Path | None = None,
    seed: int = 0,
) -> Scenario:
    """A scenario in code, validated like a file: `start` (x m, y m, θ rad), `goal` (x, y,
    radius m), `bounds` (xmin, xmax, ymin, ymax m), `obstacles` cylinders (x, y, radius, height m)."""
    from gaitplan.plan.scenario import scenario_from_dict

    arguments.check_make_scenario(name, robot, start, goal, bounds, obstacles, library, seed)
    raw = {
        "name": name,
        "robot": robot,
        "start": dict(zip(("x", "y", "theta"), map(float, start))),
        "goal": dict(zip(("x", "y", "radius"), map(float, goal))),
        "bounds": dict(zip(("xmin", "xmax", "ymin", "ymax"), map(float, bounds))),
        "obstacles": [
            {"type": "cylinder", **dict(zip(("x", "y", "radius", "height"), map(float, o)))}
            for o in obstacles
        ],
        "seed": seed,
    }
    if library is not None:
        raw["library"] = str(library)
    return scenario_from_dict(raw, f"scenario {name!r}")


def _check_adaptations(execute: str, adapts: list[str], benchmark: bool = False) -> None:
    """InputError unless executor `execute` takes the adaptation model of a run (`adapts`: one)
    or, in a `benchmark`, runs with one of `adapts` (`ExecutorKind.runs_with`)."""
    from gaitplan.plan.executors import get_executor

    kind = get_executor(execute)
    takes = kind.adaptations
    if not (kind.runs_with(adapts) if benchmark else all(a in takes for a in adapts)):
        raise InputError(
            f"adapt: {execute} takes none of {', '.join(adapts)}; it takes {', '.join(takes)}",
            "adapt",
        )


def solve(
    scenario: str | Path | Scenario,
    *,
    library: str | Path | None = None,
    planner: str | None = None,
    time_limit_s: float | None = None,
    seed: int | None = None,
    control_set: str | None = None,
    control_count: int = 15,
    control_seed: int = 0,
    progress: Callable[[int, float], None] | None = None,
    allow_world_mismatch: bool = False,
    require_switches: bool = False,
    execute: str = "open-loop",
    disturb: str | Path | None = None,
    draws: int = 1,
    clearance_m: float = 0.0,
    adapt: str = "none",
    record: str | Path | None = None,
    spawn: bool = False,
    **planner_options: object,
) -> Solution:
    """Plan a gait sequence to the scenario's goal in the nominal model, then execute it in
    MuJoCo: with `execute` ``open-loop`` (the plan's gaits in order), ``replan`` or ``policy``
    (closed loop: the executor sees only the observed pose), once per draw of `draws` from the
    disturbance `disturb` (a preset ``none``, ``mild``, ``moderate``, ``severe`` or a YAML file;
    default the model itself; draw k from ``SeedSequence([seed, k])``). The planner keeps
    `clearance_m` from the obstacles (it plans among cylinders grown by it; the robot is
    executed among the real ones). A closed-loop executor corrects the library's expectations
    from every executed primitive with the model `adapt` (``none``, ``per-gait``: a Bayesian
    correction per gait, ``gp``: a GP over the gaits' CPG parameters, ``gp+archive``: the GP
    choosing also among gaits of the builder's archive kept beside the library; or, ``replan``
    only, ``sysid``: the floor's friction and gravity identified among guesses, the gaits
    checked in the likeliest).

    Returns a `Solution`: ``.result`` (status, counts, the plan as (gait, duration s) pairs,
    ``.executed``, the ground truth of the first draw: ``reached_goal``, ``collided``,
    ``trajectory`` ``(n, 3)`` x m, y m, heading rad, and ``.executions``, one per draw),
    ``.tree`` (the search tree) and what a recording needs. "No plan" is a status, not an
    exception. A library learned in another world than the scenario's (its `world:` key) is
    refused unless `allow_world_mismatch`; then the result records the mismatch
    (``result.world_mismatch``). The informed A*'s `heuristic` is ``grid`` (default: the
    obstacle-aware cost-to-go, weight 2.0) or ``euclidean`` (straight line, weight 1.5). It uses
    a version-2 library's gait-switch table for children whose gait differs from their parent's;
    `require_switches` refuses (InputError) a control set without one.

    `planner_options` are the knobs the planners declare, by keyword (`Planner.options`;
    ``gaitplan solve --help`` lists them): A*'s `heuristic`, `heuristic_weight`,
    `max_expansions`, the OMPL planners' `propagation`, `max_propagations`, … Each is checked
    against its declaration (InputError out of range); one the planner does not read
    (`heuristic` for ``rrt``) is refused (PlannerError).

    With `record`, the solve is saved there as a Rerun recording (`write_recording`; `spawn`
    opens the viewer); the path is checked before anything is planned, and may not replace a
    file the solve reads.
    """
    from gaitplan.plan import load_problem
    from gaitplan.plan import solve as plan_and_execute
    from gaitplan.plan.adapt import ADAPTATIONS
    from gaitplan.plan.controls import RANDOM_CONTROL_SETS
    from gaitplan.plan.controls import require_switches as check_switches
    from gaitplan.plan.disturbance import MAX_DRAWS, load_disturbance
    from gaitplan.plan.executors import EXECUTORS
    from gaitplan.plan.planners import check_knobs
    from gaitplan.plan.solve import SolveRequest

    arguments.check_solve(scenario, library, progress, record, spawn)
    if time_limit_s is not None:
        checks.finite(
            time_limit_s, "time_limit_s", low=0, high=checks.MAX_TIME_LIMIT_S, low_open=True
        )
    if seed is not None:
        checks.seed(seed)
    if control_set is not None:
        checks.one_of(control_set, "control_set", RANDOM_CONTROL_SETS)
        checks.count(control_count, "control_count", high=10_000)
        checks.seed(control_seed, "control_seed")
    checks.one_of(execute, "execute", tuple(EXECUTORS))
    checks.count(draws, "draws", high=MAX_DRAWS)
    checks.finite(clearance_m, "clearance_m", low=0.0, high=10.0)
    checks.one_of(adapt, "adapt", ADAPTATIONS)
    check_knobs(planner_options)  # before any file is read; the planner's own are checked below
    _check_adaptations(execute, [adapt])
    disturbance = None if disturb is None else load_disturbance(disturb)
    problem = load_problem(
        scenario, library, control_set, control_count, control_seed, allow_world_mismatch
    )
    if require_switches:
        check_switches(problem.controls)
    request = SolveRequest.of(
        problem,
        planner=planner,
        time_limit_s=time_limit_s,
        seed=seed,
        executor=execute,
        disturbance=disturbance,
        draws=draws,
        clearance_m=clearance_m,
        adapt=adapt,
        **planner_options,
    )
    if record is not None:
        inputs = arguments.input_files(scenario, library, disturb, problem.scenario)
        check_output_path(record, inputs=inputs, flag="record")
    solution = plan_and_execute(problem, request, progress)
    if record is not None:
        write_recording(solution, record, spawn=spawn)
    return solution


def score_library(
    library: str | Path,
    suite: str | Path | Sequence[str | Path],
    out_dir: str | Path | None = None,
    *,
    planner: str | None = None,
    time_limit_s: float | None = None,
    seed: int | None = None,
    execute: str = "open-loop",
    disturb: str | Path | None = None,
    draws: int = 1,
    clearance_m: float = 0.0,
    failure_penalty_s: float | None = None,
    allow_world_mismatch: bool = False,
    on_done: Callable[[int, int, ScenarioScore], None] | None = None,
) -> LibraryScore:
    """A library's planning score: every scenario of `suite` (scenario files, or folders: the
    files their ``suite.yaml`` lists, else their ``*.yaml``) solved with `library` and executed
    (`solve`'s `planner`, `time_limit_s`, `seed`, `execute`, `disturb`, `draws`, `clearance_m`;
    unset: each scenario's own). Per scenario: the planner's status, nodes expanded, physics
    propagations, planning wall time, and per draw whether the executed robot reached the goal
    and when. The summary, ``.mean_score_s``: the mean executed time to goal (s), a missed goal
    counted at `failure_penalty_s` (default: 2 × the scenario's planning time limit), next to
    ``.goals_reached``. With `out_dir`: ``score.csv`` and ``score.md`` there. Every scenario
    and the library are loaded and checked before the first solve; `on_done(done, total,
    score)` follows the scenarios."""
    from gaitplan.bench.library_score import (
        PENALTY_TIME_LIMITS,
        LibraryScore,
        scenario_score,
        suite_scenarios,
    )
    from gaitplan.plan import load_problem
    from gaitplan.plan.planners import DEFAULT_TIME_LIMIT_S

    if failure_penalty_s is not None:
        checks.finite(failure_penalty_s, "failure_penalty_s", low=0, high=1e9, low_open=True)
    out = None if out_dir is None else _output_dir(out_dir, "out")
    paths = suite_scenarios(suite)
    library_file = Path(library)
    if not library_file.is_file():
        raise InputError(f"library {library}: no such file", "library")
    problems = [
        load_problem(p, library_file, allow_world_mismatch=allow_world_mismatch) for p in paths
    ]
    scores = []
    for path, problem in zip(paths, problems):
        solution = solve(
            path, library=library_file, planner=planner, time_limit_s=time_limit_s, seed=seed,
            allow_world_mismatch=allow_world_mismatch, execute=execute, disturb=disturb,
            draws=draws, clearance_m=clearance_m,
        )  # fmt: skip
        limit_s = time_limit_s or problem.scenario.time_limit_s or DEFAULT_TIME_LIMIT_S
        penalty_s = failure_penalty_s or PENALTY_TIME_LIMITS * limit_s
        scores.append(scenario_score(solution.result, path, limit_s, penalty_s))
        if on_done is not None:
            on_done(len(scores), len(paths), scores[-1])
    penalty = (
        f"a missed goal counted at {failure_penalty_s:g} s"
        if failure_penalty_s is not None
        else f"a missed goal counted at {PENALTY_TIME_LIMITS:g} × the scenario's time limit"
    )
    dist = None if disturb is None else Path(disturb).stem
    score = LibraryScore(str(library), tuple(scores), penalty, execute, dist)
    if out is not None:
        score.write(out)
    return score


def write_recording(solution: Solution, path: str | Path, *, spawn: bool = False) -> Path:
    """Save a solve as a Rerun recording (.rrd): obstacles, start/goal, the search tree in
    expansion order, the plan and the executed robot motion."""
    from gaitplan.viz import write_recording as record

    arguments.check_write_recording(solution, path)
    return record(solution, path, spawn=spawn)


def compare_methods(
    robot: str | RobotSpec,
    methods: Sequence[str] | str,
    trials: int,
    budget: int,
    out_dir: str | Path,
    *,
    workers: int | None = None,
    seed: int = 0,
    executor: str = "local",
    address: str | None = None,
    progress: Callable[[int, int, str, float], None] | None = None,
    world: str | Path | World | None = None,
    first_trial: int = 0,
) -> str:
    """The thesis' Fig. 5.1 on a robot: every (method, trial) build (trials `first_trial` ..
    `trials` - 1: later trials added to an experiment, its earlier ones elsewhere) with its own
    run store (re-run to resume, a larger `budget` extends), the pairs running concurrently on
    `workers` workers (default: every core / CPU) of the `executor` (``local``, or ``ray`` at
    `address`), each on its own share of them; then ``best_per_bin.csv``, ``compare.png`` and
    ``summary.md`` in `out_dir`; `progress(done, total, pair, evals_per_s)` follows all
    pairs' evaluations (`pair`: the last to report, ``name done/budget``; the rate: of all
    running pairs); every pair is learned in `world` (default Earth). Returns the summary
    (markdown)."""
    from gaitplan.worlds import resolve_world

    arguments.check_compare_methods(robot, out_dir, progress, world)
    learned_in = resolve_world(world)  # before the heavy imports: a bad world fails fast
    from gaitplan.compare import check_methods, run_experiment, write_outputs
    from gaitplan.workers import check_executor

    spec = load_robot(robot)
    arguments.robot_in_world(spec, learned_in)
    names = checks.names(methods, "methods")
    check_methods(names)
    checks.count(trials, "trials", high=1000)
    checks.count(first_trial, "first_trial", low=0, high=trials - 1)
    checks.count(budget, "budget", low=25, high=checks.MAX_BUDGET)
    checks.seed(seed)
    if workers is not None:
        checks.count(workers, "workers", high=checks.MAX_WORKERS)
    check_executor(executor, address)
    out = _output_dir(out_dir, "out")
    arguments.check_outputs(out, "compare", [spec, world])
    total = len(names) * trials * budget
    bar = None if progress is None else (lambda done, pair, rate: progress(done, total, pair, rate))
    pairs = run_experiment(
        spec.name, names, trials, budget, out, workers, seed, bar,
        executor=executor, address=address, world=learned_in, first_trial=first_trial,
    )  # fmt: skip
    return write_outputs(spec.name, names, budget, out, pairs)


def robustness(
    scenarios: Sequence[str | Path],
    executors: Sequence[str] | str,
    disturbances: Sequence[str] | str,
    out_dir: str | Path,
    *,
    draws: int = 20,
    seed: int = 0,
    clearance_m: float = 0.0,
    adapt: Sequence[str] | str = "none",
    workers: int | None = None,
    executor: str = "local",
    address: str | None = None,
    on_done: Callable[[int, int], None] | None = None,
) -> list[dict]:
    """The robustness benchmark: every scenario × executor (``open-loop``, ``replan``,
    ``policy``) × disturbance (presets or YAML files), `draws` draws each (draw k from
    ``SeedSequence([seed, k])``: the same worlds for every executor), planned in the nominal
    model (`clearance_m` from the obstacles, as `solve`), each closed-loop executor once per
    adaptation model of `adapt` (``none``, ``per-gait``, ``gp``, ``gp+archive``, ``sysid``: the
    executors that take it). Cells run on `workers` workers of the `executor` (``local``, or ``ray`` at `address`)
    and are kept in ``out_dir/cells`` as they finish (re-run to resume); then ``results.csv``
    (one row per draw), ``table.md`` (success with 90 % Wilson intervals) and ``success.png``.
    `on_done(cells_done, cells)`. Returns the rows."""
    from gaitplan.bench.robustness import run_robustness
    from gaitplan.plan.adapt import ADAPTATIONS
    from gaitplan.plan.disturbance import MAX_DRAWS, load_disturbance
    from gaitplan.plan.executors import EXECUTORS
    from gaitplan.plan.scenario import load_scenario
    from gaitplan.workers import check_executor

    if isinstance(scenarios, (str, Path)) or not scenarios:
        raise InputError("scenarios must be a non-empty list of scenario files", "scenarios")
    for path in scenarios:
        load_scenario(path)
    names = checks.names(executors, "executors")
    for name in names:
        checks.one_of(name, "executors", tuple(EXECUTORS))
    levels = checks.names(disturbances, "disturb")
    for level in levels:
        load_disturbance(level)
    levels = [
        lv if Path(lv).suffix not in (".yaml", ".yml") else str(Path(lv).absolute())
        for lv in levels
    ]
    checks.count(draws, "draws", high=MAX_DRAWS)
    checks.seed(seed)
    checks.finite(clearance_m, "clearance_m", low=0.0, high=10.0)
    adapts = checks.names(adapt, "adapt")
    for name in adapts:
        checks.one_of(name, "adapt", ADAPTATIONS)
    for name in names:
        _check_adaptations(name, adapts, benchmark=True)
    if workers is not None:
        checks.count(workers, "workers", high=checks.MAX_WORKERS)
    check_executor(executor, address)
    out = _output_dir(out_dir, "out")
    return run_robustness(
        [Path(p) for p in scenarios], names, levels, draws, out,
        seed=seed, clearance_m=clearance_m, adapts=adapts, workers=workers, executor=executor, address=address,
        on_done=on_done,
    )  # fmt: skip


def benchmark(
    scenarios: Sequence[str | Path],
    control_sets: Sequence[str] | str,
    planners: Sequence[str] | str,
    out_dir: str | Path,
    *,
    runs: int = 3,
    time_limit_s: float | None = None,
    workers: int | None = None,
    executor: str = "local",
    address: str | None = None,
    on_done: Callable[[object, int, int], None] | None = None,
    require_switches: bool = False,
    world: str | Path | World | None = None,
) -> list:
    """Every scenario × control set × planner (× runs for random sets), each run isolated in its
    own process, on `workers` workers of the `executor` (``local``, or ``ray`` at `address`: the
    output folder must then be shared by every node; default: every core / CPU); writes ``results.csv``, ``table.md`` (thesis Table 5.1) and ``benchmark.db``
    (OMPL's database for Planner Arena) in `out_dir`; `on_done(record, done, total)` follows the
    runs; `require_switches` refuses (InputError, before any run) a control set without a
    gait-switch table (library schema version 1, random sets). Every run is planned and
    executed in `world` (a preset, a world file or a `World`; default: each scenario's own
    `world:`); a library learned in another world is refused. Returns the typed run records."""
    from gaitplan.worlds import resolve_world

    arguments.check_benchmark(scenarios, out_dir, on_done, world)
    runs_in = None if world is None else resolve_world(world)  # a bad world fails fast
    from gaitplan.bench import make_jobs, run_jobs, write_outputs
    from gaitplan.workers import check_executor

    if not scenarios:
        raise InputError("scenarios: give at least one scenario file", "scenarios")
    sets = checks.names(control_sets, "control_sets")
    names = checks.names(planners, "planners")
    checks.count(runs, "runs", high=10_000)
    from gaitplan.plan.planners import DEFAULT_TIME_LIMIT_S

    if time_limit_s is None:
        time_limit_s = DEFAULT_TIME_LIMIT_S
    checks.finite(time_limit_s, "time_limit_s", low=0, high=checks.MAX_TIME_LIMIT_S, low_open=True)
    if workers is not None:
        checks.count(workers, "workers", high=checks.MAX_WORKERS)
    check_executor(executor, address)
    out = _output_dir(out_dir, "out")
    arguments.check_outputs(out, "benchmark", [*scenarios, *sets, world])
    jobs = make_jobs([str(s) for s in scenarios], sets, names, runs, time_limit_s, runs_in)
    if require_switches:
        from gaitplan.plan import load_problem
        from gaitplan.plan.controls import RANDOM_CONTROL_SETS
        from gaitplan.plan.controls import require_switches as check

        for scenario in scenarios:
            for c in sets:
                random_set = c in RANDOM_CONTROL_SETS
                check(
                    load_problem(
                        scenario,
                        None if random_set else c,
                        c if random_set else None,
                        allow_world_mismatch=True,  # the worlds were checked by make_jobs
                    ).controls
                )
    finished = []

    def done(record) -> None:
        finished.append(record)
        if on_done is not None:
            on_done(record, len(finished), len(jobs))

    records = run_jobs(
        jobs, out / "runs", workers, on_done=done, executor=executor, address=address
    )
    write_outputs(records, out, time_limit_s)
    return records


def _output_dir(path: str | Path, parameter: str) -> Path:
    """An output folder: may exist (to resume), must not be a file; created later."""
    out = Path(path)
    if out.exists() and not out.is_dir():
        raise InputError(f"{parameter} {path}: exists and is not a directory", parameter)
    for parent in out.parents:
        if parent.exists():
            if not parent.is_dir():
                raise InputError(f"{parameter} {path}: {parent} is not a directory", parameter)
            break
    return out
