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
) -> None:
    """Plan a gait sequence to the scenario's goal, execute it in MuJoCo, record it to Rerun.

    Exit code 0 if the executed plan reached the goal, 2 if no plan or it missed, 1 on bad input.
    """
    from pathlib import Path

    from rich.console import Console

    from gaitplan.library import write_json_atomic
    from gaitplan.plan import library_controls, load_scenario
    from gaitplan.plan import solve as solve_scenario
    from gaitplan.viz import write_recording

    scenario = load_scenario(scenario_path)
    planner = planner or scenario.planner_name or "astar"
    controls = library_controls(scenario, library_path)
    console = Console(stderr=True)
    with console.status("planning") as status:
        unit = "nodes expanded" if planner.startswith("astar") else "propagations"

        def progress(count: int, best_m: float) -> None:
            status.update(f"{planner}: {count} {unit}, best distance to goal {best_m:.2f} m")

        solution = solve_scenario(
            scenario,
            controls,
            planner,
            time_limit_s,
            seed,
            progress,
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


if __name__ == "__main__":
    main()
