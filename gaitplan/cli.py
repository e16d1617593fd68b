"""`gaitplan` command line: parses arguments, calls the library, prints results.

Every `GaitplanError` becomes one line on stderr and exit code 1; every `GaitplanWarning` one
line on stderr.
"""

from __future__ import annotations

import functools
import json
import math
import re
import sys
import warnings

import click

from gaitplan.errors import GaitplanError, GaitplanWarning, InputError


def _friendly_errors(fn):
    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        with warnings.catch_warnings():
            warnings.simplefilter("always", GaitplanWarning)
            previous = warnings.showwarning
            warnings.showwarning = _show_warning(previous)
            try:
                return fn(*args, **kwargs)
            except GaitplanError as exc:
                click.echo(f"error: {_error_text(exc)}", err=True)
                sys.exit(1)

    return wrapper


def _error_text(exc: GaitplanError) -> str:
    """The message, with the library parameter it names (`InputError.parameter`) as its flag."""
    text = str(exc)
    parameter = getattr(exc, "parameter", None)
    if parameter is None:
        return text
    flag = _flag_of(parameter)
    if re.match(rf"{re.escape(parameter)}\b", text):
        return flag + text[len(parameter) :]
    return f"{flag}: {text}"


def _flag_of(parameter: str) -> str:
    """The running command's option for a library parameter (``run_dir`` -> ``--run-dir``)."""
    dashed = "--" + parameter.replace("_", "-")
    context = click.get_current_context(silent=True)
    for option in context.command.params if context else []:
        if isinstance(option, click.Option) and (
            option.name == parameter or dashed in option.opts or f"-{parameter}" in option.opts
        ):
            return option.opts[0]
    return dashed


def _show_warning(fallback):
    def show(message, category, filename, lineno, file=None, line=None):
        if issubclass(category, GaitplanWarning):
            click.echo(f"warning: {message}", err=True)
        else:
            fallback(message, category, filename, lineno, file, line)

    return show


def parse_param_overrides(text: str | None) -> dict[str, float]:
    """'nu=1.2,dphi=-0.5' -> {'nu': 1.2, 'dphi': -0.5}; InputError naming the bad item."""
    values: dict[str, float] = {}
    if not text:
        return values
    for item in text.split(","):
        name, sep, raw = item.partition("=")
        name, raw = name.strip(), raw.strip()
        if not sep or not name:
            raise InputError(f"--params: expected name=value, got {item!r}")
        try:
            value = float(raw)
        except ValueError:
            raise InputError(f"--params: {name} must be a number, got {raw!r}") from None
        if not math.isfinite(value):
            raise InputError(f"--params: {name} must be a finite number, got {raw!r}")
        values[name] = value
    return values


@click.group()
@click.version_option(package_name="gaitplan")
def main() -> None:
    """Learn libraries of rhythmic CPG gaits and plan with them."""


@main.command()
@click.option("--json", "as_json", is_flag=True, help="Print the specs as JSON.")
@_friendly_errors
def robots(as_json: bool) -> None:
    """List the registered robots with parameters, bins and thresholds."""
    from gaitplan.robots import ROBOTS

    specs = [spec.to_dict() for spec in ROBOTS.values()]
    if as_json:
        click.echo(json.dumps(specs, indent=2))
        return
    for spec in specs:
        click.echo(f"{spec['name']}: {spec['description']}")
        click.echo(f"  cpg: {spec['cpg']}   actuators: {', '.join(spec['actuators'])}")
        click.echo(f"  reference point: {spec['reference_point']}")
        click.echo(f"  heading: {spec['heading']}")
        click.echo("  parameters:")
        for p in spec["params"]:
            click.echo(
                f"    {p['name']:<10} [{p['low']:g}, {p['high']:g}] {p['unit']:<4} "
                f"default {p['default']:.4g}  {p['doc']}"
            )
        edges = ", ".join(f"{e:g}" for e in spec["yaw_rate_bin_edges_deg_s"])
        click.echo(f"  yaw-rate bins ({spec['n_bins']}), edges deg/s: {edges}")
        st = spec["stability"]
        click.echo(
            f"  stable: forward velocity >= {st['min_forward_velocity_m_s']} m/s, yaw rate within "
            f"±{st['max_yaw_rate_deviation_deg_s']} deg/s, up axis z >= {st['min_up_z']}"
        )
        click.echo(
            f"  settle {spec['settle_duration_s']} s, measure {spec['measure_duration_s']} s, "
            f"primitive {spec['primitive_duration_s']} s"
        )


@main.command()
@click.option(
    "--robot", "robot_name", default="snake7", show_default=True, help="Registered robot."
)
@click.option("--params", "params_text", default=None, help="Overrides, e.g. nu=1.2,dphi=-0.8.")
@click.option("--seed", default=0, show_default=True, type=int, help="Seed of the perturbed start.")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object.")
@_friendly_errors
def evaluate(robot_name: str, params_text: str | None, seed: int, as_json: bool) -> None:
    """Simulate one gait and print its steady-state motion."""
    from gaitplan.evaluate import Evaluator
    from gaitplan.robots import get_robot

    spec = get_robot(robot_name)
    params = spec.params_from_mapping(parse_param_overrides(params_text))
    outcome = Evaluator(spec).evaluate(params, seed=seed)
    if as_json:
        click.echo(json.dumps(outcome.to_dict()))
        return
    named = ", ".join(f"{n}={v:.4g}" for n, v in zip(spec.param_names, params))
    t = outcome.transition
    click.echo(f"{spec.name} gait: {named}")
    click.echo(
        f"  forward velocity {outcome.forward_velocity_m_s:.3f} m/s, yaw rate "
        f"{outcome.yaw_rate_deg_s:.2f} deg/s (window spread {outcome.yaw_rate_spread_deg_s:.2f})"
    )
    click.echo(
        f"  stable {outcome.stable}, bin {outcome.bin}, diverged {outcome.diverged}, "
        f"tipped {outcome.tipped}"
    )
    click.echo(
        f"  per {t.duration_s:g} s primitive: dx {t.dx_m:.3f} m, dy {t.dy_m:.3f} m, "
        f"dtheta {t.dtheta_rad:.3f} rad"
    )


# ---------------------------------------------------------------- planning


@main.command()
@click.argument("scenario_path", metavar="SCENARIO", type=click.Path(dir_okay=False))
@click.option(
    "--planner", default=None, help="astar (default), astar-plain, rrt, kpiece, est or sst."
)
@click.option(
    "--propagation",
    type=click.Choice(["physics", "expected"]),
    default="physics",
    show_default=True,
    help="OMPL planners: simulate each edge in MuJoCo, or compose expected transitions.",
)
@click.option(
    "--max-propagations",
    "max_propagations",
    default=None,
    type=click.IntRange(min=1),
    help="OMPL planners: stop after N propagations (same seed + budget => same plan).",
)
@click.option(
    "--library",
    "library_path",
    default=None,
    type=click.Path(dir_okay=False),
    help="Gait library (overrides the scenario's).",
)
@click.option(
    "--time-limit",
    "time_limit_s",
    default=None,
    type=click.FloatRange(min=0, min_open=True),
    help="Planning time limit in seconds.",
)
@click.option(
    "--seed", default=None, type=click.IntRange(min=0), help="Overrides the scenario's seed."
)
@click.option(
    "--rrd",
    "rrd_path",
    default=None,
    type=click.Path(dir_okay=False),
    help="Recording path (default runs/<scenario>/<planner>.rrd).",
)
@click.option("--spawn", is_flag=True, help="Open the Rerun viewer on the recording.")
@click.option(
    "--out",
    "out_path",
    default=None,
    type=click.Path(dir_okay=False),
    help="Write the result JSON here.",
)
@click.option(
    "--control-set",
    "control_set",
    default=None,
    help="random-cpg or random-torque instead of a library (needs a planner without expectations, e.g. astar-plain).",
)
@click.option(
    "--control-count",
    default=15,
    show_default=True,
    type=click.IntRange(min=1),
    help="Controls in a random set.",
)
@click.option(
    "--control-seed",
    default=0,
    show_default=True,
    type=click.IntRange(min=0),
    help="Seed of a random set.",
)
@click.option(
    "--heuristic-weight",
    default=None,
    type=click.FloatRange(min=1.0),
    help="A* f = g + w·h (default 1.5; 1 = textbook A*).",
)
@_friendly_errors
def solve(
    scenario_path,
    planner,
    propagation,
    max_propagations,
    library_path,
    time_limit_s,
    seed,
    rrd_path,
    spawn,
    out_path,
    control_set,
    control_count,
    control_seed,
    heuristic_weight,
) -> None:
    """Plan a gait sequence to the scenario's goal, execute it in MuJoCo, record it to Rerun.

    Exit code 0 if the executed plan reached the goal, 2 if no plan or it missed, 1 on bad input.
    """
    from pathlib import Path

    from rich.console import Console

    from gaitplan.library import write_json_atomic
    from gaitplan.plan import get_planner, load_problem, solve
    from gaitplan.viz import write_recording

    problem = load_problem(scenario_path, library_path, control_set, control_count, control_seed)
    scenario = problem.scenario
    planner = planner or problem.default_planner
    unit = get_planner(planner).progress_unit
    with Console(stderr=True).status("planning") as status:

        def progress(count: int, best_m: float) -> None:
            status.update(f"{planner}: {count} {unit}, best distance to goal {best_m:.2f} m")

        solution = solve(
            scenario,
            problem.controls,
            planner,
            time_limit_s,
            seed,
            progress,
            heuristic_weight=heuristic_weight,
            propagation=propagation,
            max_propagations=max_propagations,
        )
    result = solution.result
    rrd = Path(rrd_path) if rrd_path else Path("runs") / scenario.name / f"{planner}.rrd"
    write_recording(solution, rrd, spawn=spawn)
    if out_path:
        write_json_atomic(out_path, result.to_dict())
    ex = result.executed
    click.echo(
        f"{scenario.name}: {planner} {result.status} | {result.nodes_expanded} nodes expanded, "
        f"{result.physics_propagations} physics propagations, {result.wall_time_s:.1f} s wall"
    )
    if ex is not None:
        click.echo(
            f"  plan: {len(result.plan)} gaits, {sum(d for _, d in result.plan):.1f} s | executed: "
            f"reached_goal={ex.reached_goal} collided={ex.collided} "
            f"final distance {ex.final_distance_m:.2f} m"
        )
    click.echo(f"  recording: {rrd}" + (f" | result: {out_path}" if out_path else ""))
    sys.exit(0 if result.reached_goal else 2)


@main.command()
@click.argument("rrd_path", metavar="FILE.rrd", type=click.Path(exists=True, dir_okay=False))
def view(rrd_path) -> None:
    """Open a saved recording in the Rerun viewer shipped with rerun-sdk."""
    from gaitplan.viz import view as open_viewer

    open_viewer(rrd_path)


# ---------------------------------------------------------------- planning benchmark


@main.command()
@click.argument("scenarios", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option(
    "--control-sets",
    required=True,
    help="Comma list: random-torque, random-cpg and/or library files.",
)
@click.option("--planners", default="astar", show_default=True, help="Comma list of planners.")
@click.option(
    "--runs",
    default=3,
    show_default=True,
    type=click.IntRange(min=1),
    help="Runs per random control set.",
)
@click.option(
    "--time-limit",
    "time_limit_s",
    default=300.0,
    show_default=True,
    type=click.FloatRange(min=0, min_open=True),
)
@click.option(
    "--workers", default=None, type=click.IntRange(min=1), help="Parallel runs (default: cores)."
)
@click.option(
    "--out", "out_dir", required=True, type=click.Path(file_okay=False), help="Output folder."
)
@_friendly_errors
def benchmark(scenarios, control_sets, planners, runs, time_limit_s, workers, out_dir) -> None:
    """Run every scenario × control set × planner (× runs) and write Table 5.1 + an OMPL database."""
    import os
    from pathlib import Path

    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeElapsedColumn

    from gaitplan.bench import make_jobs, run_jobs, write_outputs

    sets = [c.strip() for c in control_sets.split(",") if c.strip()]
    names = [p.strip() for p in planners.split(",") if p.strip()]
    out = Path(out_dir)
    jobs = make_jobs(scenarios, sets, names, runs, time_limit_s)
    with Progress(
        "[progress.description]{task.description}",
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
    ) as bar:
        task = bar.add_task("benchmark runs", total=len(jobs))
        records = run_jobs(
            jobs, out / "runs", workers or os.cpu_count() or 1, on_done=lambda r: bar.advance(task)
        )
    table = write_outputs(records, out, time_limit_s)
    failed = sum(not r.ok for r in records)
    click.echo(table)
    click.echo(
        f"{len(records)} runs ({failed} crashed or killed) -> {out}/results.csv, table.md, benchmark.db"
    )


# ---------------------------------------------------------------- library building


@main.command("build-library")
@click.option("--robot", "robot_name", default=None, help="Registered robot [default: snake7].")
@click.option(
    "--method",
    default=None,
    help="mc, knn, bo, boknn, boknn-transfer or map-elites [required unless --resume].",
)
@click.option(
    "--budget", type=int, default=None, help="Evaluations in total [required unless --resume]."
)
@click.option(
    "--workers",
    type=int,
    default=None,
    help="Concurrent evaluations [default: cores; a resumed run: its own].",
)
@click.option("--seed", type=int, default=None, help="Run seed [default: 0].")
@click.option(
    "--out", "out_path", default=None, help="Library JSON [default: RUN_DIR/library.json]."
)
@click.option(
    "--run-dir", default=None, help="Run directory [default: runs/ROBOT_METHOD_sSEED_TIME]."
)
@click.option("--resume", "resume_dir", default=None, help="Continue the run in this directory.")
@click.option("--executor", type=click.Choice(["local", "ray"]), default="local", show_default=True)
@click.option("--address", default=None, help="Ray cluster address (with --executor ray).")
@click.option("--quiet", is_flag=True, help="No progress bar.")
@_friendly_errors
def build_library(
    robot_name,
    method,
    budget,
    workers,
    seed,
    out_path,
    run_dir,
    resume_dir,
    executor,
    address,
    quiet,
) -> None:
    """Build a gait library: one fastest stable gait per yaw-rate bin."""
    from gaitplan.learn import BuildSession
    from gaitplan.learn.progress import RichProgress

    executor_options = dict(workers=workers, executor=executor, address=address)
    if resume_dir is not None:
        if run_dir is not None or out_path is not None:
            raise InputError("--resume continues a run in place; drop --run-dir/--out")
        session = BuildSession.resume(
            resume_dir,
            budget=budget,
            robot=robot_name,
            method=method,
            seed=seed,
            **executor_options,
        )
    else:
        if method is None or budget is None:
            raise InputError("--method and --budget are required (or --resume RUN_DIR)")
        session = BuildSession.start(
            robot_name or "snake7",
            method,
            budget,
            seed=0 if seed is None else seed,
            run_dir=run_dir,
            out=out_path,
            **executor_options,
        )
    with session:
        if quiet:
            report = session.run()
        else:
            with RichProgress(session.budget, session.n_stored) as bar:
                report = session.run(bar.update)
    lib = report.library
    click.echo(
        f"wrote {report.out}: {len(lib.gaits)}/{lib.n_bins} bins, "
        f"{lib.provenance.evaluations_used} evaluations ({report.n_replayed} replayed), "
        f"{report.wall_time_s:.1f} s on {report.n_workers} workers; run dir {report.run_dir}"
    )
    _echo_library_table(lib)


@main.command()
@click.argument("library_path", metavar="LIBRARY")
@_friendly_errors
def show(library_path: str) -> None:
    """Print a gait library as a table, one row per bin."""
    from gaitplan.library import load_library

    lib = load_library(library_path)
    p = lib.provenance
    click.echo(
        f"{library_path}: robot {lib.robot} (model {lib.model_hash}), {len(lib.gaits)}/{lib.n_bins} "
        f"bins; method {p.method}, seed {p.seed}, {p.evaluations_used}/{p.budget} evaluations, "
        f"{p.wall_time_s:.0f} s, gaitplan {p.gaitplan_version}"
    )
    _echo_library_table(lib)


def _echo_library_table(lib) -> None:
    gaits = {g.bin: g for g in lib.gaits}
    click.echo(
        f"{'bin':>3} {'yaw range deg/s':>16} {'v m/s':>6} {'yaw deg/s':>9} {'dx m':>6} "
        f"{'dy m':>6} {'dth rad':>7} {'evals':>5}  params ({', '.join(lib.param_names)})"
    )
    for k in range(lib.n_bins):
        lo, hi = lib.bin_edges_deg_s[k], lib.bin_edges_deg_s[k + 1]
        g = gaits.get(k)
        if g is None:
            click.echo(f"{k:>3} {f'[{lo:g}, {hi:g})':>16} {'-':>6}")
            continue
        t = g.transition
        click.echo(
            f"{k:>3} {f'[{lo:g}, {hi:g})':>16} {g.forward_velocity_m_s:6.3f} "
            f"{g.yaw_rate_deg_s:9.2f} {t.dx_m:6.3f} {t.dy_m:6.3f} {t.dtheta_rad:7.3f} "
            f"{g.n_evaluations:5d}  {' '.join(f'{v:.3g}' for v in g.params)}"
        )


# ---------------------------------------------------------------- optimizer comparison


@main.command()
@click.option(
    "--robot", "robot_name", default="snake7", show_default=True, help="Registered robot."
)
@click.option(
    "--methods",
    default="mc,knn,bo,boknn",
    show_default=True,
    help="Comma list (mc, knn, bo, boknn, boknn-transfer, map-elites).",
)
@click.option("--trials", default=10, show_default=True, type=click.IntRange(min=1))
@click.option(
    "--budget",
    required=True,
    type=click.IntRange(min=25),
    help="Evaluations per (method, trial); a larger one extends a finished experiment.",
)
@click.option(
    "--workers",
    default=None,
    type=click.IntRange(min=1),
    help="Parallel evaluations (default: cores).",
)
@click.option("--seed", default=0, show_default=True, type=click.IntRange(min=0))
@click.option(
    "--out",
    "out_dir",
    required=True,
    type=click.Path(file_okay=False),
    help="Output folder (re-run to resume).",
)
@_friendly_errors
def compare(robot_name, methods, trials, budget, workers, seed, out_dir) -> None:
    """Compare library-building methods over trials (thesis Fig. 5.1): CSV, PNG, markdown."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from gaitplan.compare import check_methods, run_experiment, write_outputs
    from gaitplan.robots import get_robot

    get_robot(robot_name)
    names = [m.strip() for m in methods.split(",") if m.strip()]
    check_methods(names)
    columns = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(),
               TextColumn("{task.fields[pair]} {task.fields[rate]:.1f} eval/s"), TimeElapsedColumn())  # fmt: skip
    with Progress(*columns) as progress:
        task = progress.add_task("compare", total=len(names) * trials * budget, pair="", rate=0.0)

        def bar(done, pair, rate):
            progress.update(task, completed=done, pair=pair, rate=rate)

        pairs = run_experiment(robot_name, names, trials, budget, out_dir, workers, seed, bar)
    click.echo(write_outputs(robot_name, names, trials, budget, out_dir, pairs))


# ---------------------------------------------------------------- sparsity study


@main.command()
@click.option("--robot", "robot_name", required=True, help="Registered robot.")
@click.option("-n", "n_samples", default=20000, show_default=True, type=int, help="Samples.")
@click.option("--seed", default=0, show_default=True, type=int, help="Seed of the sample set.")
@click.option("--out", "out_dir", required=True, type=click.Path(file_okay=False), help="Folder.")
@click.option("--workers", default=2, show_default=True, type=int, help="Worker processes.")
@_friendly_errors
def sample(robot_name: str, n_samples: int, seed: int, out_dir: str, workers: int) -> None:
    """Evaluate N uniform random gaits (resumable); write CSV, summary and scatter plot."""
    from pathlib import Path

    from rich.progress import Progress

    from gaitplan.evaluate.sampling import check_n_samples, run_sampling, write_report
    from gaitplan.robots import get_robot

    spec = get_robot(robot_name)
    check_n_samples(n_samples)
    out = Path(out_dir)
    with Progress() as bar:
        task = bar.add_task(f"{spec.name} samples", total=n_samples)
        run_sampling(
            spec, n_samples, seed, out, workers, progress=lambda d, t: bar.update(task, completed=d)
        )
    summary = write_report(spec, out)
    click.echo(
        f"{summary['n_samples']} samples: {100 * summary['unstable_fraction']:.1f} % unstable; "
        "per bin: " + ", ".join(str(b["count"]) for b in summary["per_bin"])
    )
    click.echo(f"wrote {out / 'samples.csv'}, summary.json, summary.md, scatter.png")


if __name__ == "__main__":
    main()
