"""`gaitplan` command line: parse arguments, call one `gaitplan.api` function, print the result.

Exit codes, for every command: 0 success; 1 bad input (one line on stderr: a usage error, a bad
file, flag or value); 2 only from `solve` when there is no plan or the executed plan missed the
goal. The error policy and the shared options are in `gaitplan.cli_options`.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import click

from gaitplan import api
from gaitplan.arguments import input_files
from gaitplan.cli_learn import build_library, compare, sample
from gaitplan.cli_library import library as library_commands
from gaitplan.cli_options import (
    GaitplanGroup,
    LazyProgress,
    ParamOverrides,
    PlannerCommand,
    RegistryHelp,
    default_time_limit_s,
    executor_choices,
    executor_options,
    out_dir_option,
    planner_choices,
    require_switches_option,
    robot_option,
    seed_option,
    workers_option,
    world_option,
)
from gaitplan.files import check_output_path


@click.group(cls=GaitplanGroup)
@click.version_option(package_name="gaitplan")
def main() -> None:
    """Learn libraries of rhythmic CPG gaits and plan with them."""


@main.command()
@click.argument("files", nargs=-1, metavar="[FILE]...")
@click.option("--robot", "robot_files", multiple=True, hidden=True)  # as the other commands say
@click.option("--json", "as_json", is_flag=True, help="Print the specs as JSON.")
def robots(files: tuple[str, ...], robot_files: tuple[str, ...], as_json: bool) -> None:
    """List every robot (built-in, plugin, shipped file, files read) with its source, parameters,
    bins, thresholds; with robot FILEs (or --robot FILE), read and list those."""
    from gaitplan.robots.listing import describe

    def skipped(name: str, error: str) -> None:  # e.g. the Ant without Gymnasium
        click.echo(f"note: shipped robot {name!r} not listed: {error}", err=True)

    specs = api.list_robots(files + robot_files, on_skipped=skipped)
    if as_json:
        click.echo(json.dumps([spec.to_dict() for spec in specs], indent=2))
        return
    for spec in specs:
        click.echo(describe(spec))


@main.command()
@robot_option()
@click.option(
    "--params", type=ParamOverrides(), default=None, help="Overrides, e.g. nu=1.2,dphi=-0.8."
)
@seed_option(help="Seed of the perturbed start.")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object.")
@world_option()
def evaluate(robot_name: str, params: dict | None, seed: int, as_json: bool, world) -> None:
    """Simulate one gait and print its steady-state motion."""
    click.echo(api.evaluate_text(robot_name, params or {}, seed=seed, world=world, as_json=as_json))


# ---------------------------------------------------------------- planning


@main.command(cls=PlannerCommand)
@click.argument("scenario_path", metavar="SCENARIO")
@click.option("--planner", default=None, cls=RegistryHelp, help_of=planner_choices)
@click.option(
    "--library", "library_path", default=None, help="Gait library (overrides the scenario's)."
)
@click.option(
    "--time-limit", "time_limit_s", type=float, default=None, help="Planning time limit, s."
)
@seed_option(default=None, help="Overrides the scenario's seed.")
@click.option(
    "--rrd", "rrd_path", default=None, help="Recording [default: runs/<scenario>/<planner>.rrd]."
)
@click.option("--spawn", is_flag=True, help="Open the Rerun viewer on the recording.")
@click.option("--out", "out_path", default=None, help="Write the result JSON here.")
@click.option(
    "--control-set", default=None, help="random-cpg or random-torque instead of a library."
)
@click.option(
    "--control-count", type=int, default=15, show_default=True, help="Controls in a random set."
)
@click.option(
    "--control-seed", type=int, default=0, show_default=True, help="Seed of a random set."
)
@click.option(
    "--allow-world-mismatch",
    is_flag=True,
    help="Plan with a library learned in another world than the scenario's (recorded).",
)
@require_switches_option
@click.option(
    "--execute", default="open-loop", show_default=True, cls=RegistryHelp, help_of=executor_choices
)
@click.option(
    "--disturb",
    default=None,
    help="Execution world: a preset (none, mild, moderate, severe) or a disturbance YAML file.",
)
@click.option("--draws", type=int, default=1, show_default=True, help="Disturbance draws.")
@click.option(
    "--clearance",
    "clearance_m",
    type=float,
    default=0.0,
    show_default=True,
    help="Plan this far (m) from the obstacles (they are grown by it for the planner).",
)
@click.option(
    "--adapt", default="none", show_default=True,
    help="Adapt online (replan/policy only): correct the gaits' motions with per-gait, gp or "
    "gp+archive (the GP also over the builder's archive beside the library), or identify "
    "friction and gravity with sysid (replan only); none.",
)  # fmt: skip
def solve(scenario_path, library_path, rrd_path, out_path, spawn, **options) -> None:
    """Plan a gait sequence to the scenario's goal, execute it in MuJoCo, record it to Rerun.

    Exit code 0 if every executed run reached the goal, 2 if no plan or one missed, 1 on bad
    input.
    """
    from rich.console import Console

    from gaitplan.files import write_json_atomic
    from gaitplan.plan import get_planner, load_scenario
    from gaitplan.plan.problem import planner_for
    from gaitplan.plan.summary import default_recording_path, recording_text, solve_text

    scenario = load_scenario(scenario_path)
    planner = planner_for(scenario, options.pop("planner"))
    inputs = [scenario_path, *[p for p in (library_path or scenario.library_path,) if p]]
    inputs += input_files(scenario, library_path)  # the robot's files too (issue 35)
    if out_path is not None:
        check_output_path(out_path, inputs=inputs, flag="--out")
    rrd = Path(rrd_path or default_recording_path(scenario.name, planner, library_path))
    rrd_existed = rrd.exists()
    check_output_path(rrd, inputs=inputs + ([out_path] if out_path else []), flag="--rrd")
    with Console(stderr=True).status("planning") as status:

        def progress(count: int, best_m: float) -> None:
            unit = get_planner(planner).progress_unit  # planner checked by api.solve by now
            status.update(f"{planner}: {count} {unit}, best distance to goal {best_m:.2f} m")

        solution = api.solve(
            scenario,
            library=library_path,
            planner=planner,
            progress=progress,
            record=rrd,
            spawn=spawn,
            **options,
        )
    result = solution.result
    if out_path:
        write_json_atomic(out_path, result.to_dict())
    click.echo(solve_text(result, scenario.goal))
    click.echo(
        f"  {recording_text(rrd, rrd_existed)}" + (f" | result: {out_path}" if out_path else "")
    )
    sys.exit(0 if result.reached_goal else 2)


@main.command()
@click.argument("rrd_path", metavar="FILE.rrd")
def view(rrd_path) -> None:
    """Open a saved recording in the Rerun viewer shipped with rerun-sdk (localhost only).

    The viewer keeps anonymous usage analytics; `python -m rerun analytics disable` stops them."""
    api.view(rrd_path)


@main.command()
@click.argument("scenarios", nargs=-1, required=True)
@click.option(
    "--control-sets",
    required=True,
    help="Comma list: random-torque, random-cpg and/or library files.",
)
@click.option(
    "--planners", default="astar", show_default=True, cls=RegistryHelp,
    help_of=lambda: "Comma list. " + planner_choices(),
)  # fmt: skip
@click.option("--runs", type=int, default=3, show_default=True, help="Runs per random control set.")
@click.option(
    "--time-limit", "time_limit_s", type=float, default=None, cls=RegistryHelp,
    help_of=lambda: f"Per run, s [default: {default_time_limit_s():g}].",
)  # fmt: skip
@workers_option(help="Parallel runs [default: cores].")
@executor_options
@out_dir_option("Output folder.")
@require_switches_option
@world_option("World of every run: earth, moon, mars or a YAML file [default: each scenario's].")
def benchmark(scenarios, control_sets, planners, out_dir, **options) -> None:
    """Run every scenario × control set × planner (× runs) and write Table 5.1 + an OMPL database."""
    from rich.progress import BarColumn, MofNCompleteColumn, TimeElapsedColumn

    from gaitplan.bench import markdown_table

    with LazyProgress(BarColumn(), MofNCompleteColumn(), TimeElapsedColumn()) as bar:
        records = api.benchmark(
            scenarios, control_sets, planners, out_dir,
            on_done=lambda record, done, total: bar.update(completed=done, total=total), **options,
        )  # fmt: skip
    click.echo(markdown_table(records))
    failed = sum(not r.ok for r in records)
    click.echo(
        f"{len(records)} runs ({failed} crashed or killed) -> {out_dir}/results.csv, table.md, benchmark.db"
    )


@main.command()
@click.argument("scenarios", nargs=-1, required=True)
@click.option(
    "--executors", default="open-loop,replan,policy", show_default=True, cls=RegistryHelp,
    help_of=lambda: "Comma list. " + executor_choices(),
)  # fmt: skip
@click.option(
    "--disturb", "disturbances", default="none,mild,moderate,severe", show_default=True,
    help="Comma list of disturbances: presets or YAML files.",
)  # fmt: skip
@click.option("--draws", type=int, default=20, show_default=True, help="Draws per cell.")
@click.option(
    "--clearance", "clearance_m", type=float, default=0.0, show_default=True,
    help="Plan this far (m) from the obstacles.",
)  # fmt: skip
@seed_option(help="Seed of the draws (draw k: SeedSequence([seed, k])).")
@workers_option(help="Parallel cells [default: cores].")
@executor_options
@out_dir_option("Output folder (re-run to resume).")
@click.option(
    "--adapt", default="none", show_default=True,
    help="Comma list of adaptation models for the closed-loop executors: none, per-gait, gp, "
    "gp+archive, sysid (replan only).",
)  # fmt: skip
def robustness(scenarios, executors, disturbances, out_dir, **options) -> None:
    """Success of every scenario × executor × disturbance over N draws: results.csv, table.md."""
    from rich.progress import BarColumn, MofNCompleteColumn, TimeElapsedColumn

    with LazyProgress(BarColumn(), MofNCompleteColumn(), TimeElapsedColumn()) as bar:
        api.robustness(
            scenarios, executors, disturbances, out_dir,
            on_done=lambda done, total: bar.update(completed=done, total=total), **options,
        )  # fmt: skip
    click.echo((Path(out_dir) / "table.md").read_text())
    click.echo(f"-> {out_dir}/results.csv, table.md, success.png")


@main.command("export-mprim")
@click.argument("library_path", metavar="LIBRARY")
@click.option("--resolution", "resolution_m", type=float, required=True, help="Lattice cell, m.")
@click.option("--angles", "n_angles", type=int, required=True, help="Heading bins.")
@click.option("--out", "out_path", required=True, help="The .mprim file to write.")
def export_mprim(library_path: str, resolution_m: float, n_angles: int, out_path: str) -> None:
    """Write the library's expected motions as an SBPL lattice motion-primitive file."""
    mprim = api.export_mprim(library_path, out_path, resolution_m=resolution_m, n_angles=n_angles)
    click.echo(
        f"{out_path}: {len(mprim.primitives)} primitives ({n_angles} angles, {resolution_m:g} m)"
    )


@main.command("export-lattice")
@click.argument("library_path", metavar="LIBRARY")
@click.option("--resolution", "resolution_m", type=float, default=0.05, show_default=True,
              help="Lattice cell (the costmap's), m.")  # fmt: skip
@click.option("--angles", "n_angles", type=int, default=16, show_default=True, help="Headings.")
@click.option("--out", "out_path", required=True, help="The control-set JSON to write.")
@robot_option(default=None)
def export_lattice(
    library_path: str, resolution_m: float, n_angles: int, out_path: str, robot_name: str | None
) -> None:
    """Write the library's expected motions as a Nav2 Smac state-lattice control set (JSON)."""
    lattice = api.export_lattice(
        library_path, out_path, resolution_m=resolution_m, n_angles=n_angles, robot=robot_name
    )
    click.echo(
        f"{out_path}: {len(lattice.primitives)} primitives ({n_angles} headings, "
        f"{resolution_m:g} m, turning radius {lattice.turning_radius_m:.3f} m; "
        f"{lattice.n_dropped} left out: they end where they start)"
    )


@main.command()
@click.argument("library_path", metavar="LIBRARY")
@robot_option(default=None)
def show(library_path: str, robot_name: str | None) -> None:
    """Print a gait library as a table, one row per bin (--robot FILE for a file robot's)."""
    click.echo(api.library_text(library_path, robot=robot_name))


main.add_command(build_library)
main.add_command(compare)
main.add_command(sample)
main.add_command(library_commands)

if __name__ == "__main__":
    main()
