"""`gaitplan` command line: parses arguments, calls the library, prints results.

Every `GaitplanError` becomes one line on stderr and exit code 1.
"""

from __future__ import annotations

import functools
import json
import math
import sys

import click

from gaitplan.errors import GaitplanError, InputError


def _friendly_errors(fn):
    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except GaitplanError as exc:
            click.echo(f"error: {exc}", err=True)
            sys.exit(1)

    return wrapper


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


# ---------------------------------------------------------------- library building (issue 4)


@main.command("build-library")
@click.option("--robot", "robot_name", default=None, help="Registered robot [default: snake7].")
@click.option(
    "--method",
    type=click.Choice(["mc", "knn", "bo", "boknn"]),
    default=None,
    help="Builder method [required unless --resume].",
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
    import time

    from gaitplan.build import (
        BuildSettings,
        EvaluatorFactory,
        RunStore,
        make_executor,
        resume_settings,
        run_build,
        start_run,
    )
    from gaitplan.build.progress import RichProgress

    if resume_dir is not None:
        if run_dir is not None or out_path is not None:
            raise InputError("--resume continues a run in place; drop --run-dir/--out")
        store = RunStore.open(resume_dir)
        settings = resume_settings(store)
        for flag, given, stored in (
            ("--robot", robot_name, settings.robot),
            ("--method", method, settings.method),
            ("--seed", seed, settings.seed),
        ):
            if given is not None and given != stored:
                raise InputError(f"{flag} {given} differs from the resumed run's {stored}")
    else:
        if method is None or budget is None:
            raise InputError("--method and --budget are required (or --resume RUN_DIR)")
        robot_name, seed = robot_name or "snake7", 0 if seed is None else seed
        run_dir = run_dir or f"runs/{robot_name}_{method}_s{seed}_{time.strftime('%Y%m%d-%H%M%S')}"
        out_path = out_path or f"{run_dir}/library.json"
        settings = BuildSettings(robot_name, method, budget, seed, out_path)
    if resume_dir is not None and workers is None:
        workers = store.meta().get("workers")  # a resumed run keeps its worker count
    # The executor first: a run directory is only created once its workers exist.
    pool = make_executor(executor, EvaluatorFactory(settings.robot), workers, address)
    if resume_dir is None:
        try:
            store = start_run(settings, run_dir)
        except BaseException:
            pool.close()
            raise
    store.set_meta("workers", pool.n_workers)
    try:
        report = run_build(
            store,
            pool,
            progress_factory=None if quiet else (lambda total, done: RichProgress(total, done)),
            budget=budget if resume_dir is not None else None,
        )
    finally:
        pool.close()
        store.close()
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


if __name__ == "__main__":
    main()
