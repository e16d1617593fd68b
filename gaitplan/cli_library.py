"""`gaitplan library …`: commands that rewrite a gait library (a small group of `gaitplan.cli`)."""

from __future__ import annotations

import click

from gaitplan import api
from gaitplan.cli_options import (
    GaitplanGroup,
    RegistryHelp,
    executor_choices,
    executor_options,
    planner_choices,
    robot_option,
    seed_option,
    switch_bar,
    workers_option,
)
from gaitplan.errors import InputError


@click.group("library", cls=GaitplanGroup)
def library() -> None:
    """Rewrite gait libraries (gaitplan show prints one)."""


@library.command("add-switches")
@click.argument("library_path", metavar="IN.json")
@click.option("--out", "out_path", required=True, help="The version-3 library to write.")
@robot_option(default=None)
@workers_option(help="Parallel gaits [default: cores].")
@executor_options
@click.option(
    "--from-rest-only", is_flag=True,
    help="Keep a version-2 library's pair table; add only the from-rest row (n × 8 primitives).",
)  # fmt: skip
def add_switches(library_path: str, out_path: str, robot_name: str | None, **options) -> None:
    """Simulate a library's gait-switch table (every ordered pair of gaits, and each gait's
    first primitive from rest) and write it as schema version 3; the gaits are copied unchanged."""
    with switch_bar() as bar:
        lib = api.add_switches(
            library_path, out_path, robot=robot_name, progress=bar.count, **options
        )
    s = lib.switch
    click.echo(
        f"wrote {out_path}: switch table {len(lib.gaits)}×{len(lib.gaits)} from "
        f"{s.n_starts} start(s) × {s.n_snapshots} snapshots, {s.n_simulated} primitives "
        f"simulated (the from-rest row: {len(lib.gaits)} × {s.n_rest_starts} starts), "
        f"{s.n_dropped} diverged switches left out"
    )


@library.command("add-short-primitives")
@click.argument("library_path", metavar="IN.json")
@click.option("--out", "out_path", required=True, help="The version-4 library to write.")
@click.option(
    "--durations", "durations", default=None, metavar="S[,S...]",
    help="Short primitive durations, s, comma-separated [default: the robot file's "
    "short_primitive_durations_s].",
)  # fmt: skip
@robot_option(default=None)
@workers_option(help="Parallel gaits [default: cores].")
@executor_options
def add_short_primitives(
    library_path: str, out_path: str, durations: str | None, robot_name: str | None, **options
) -> None:
    """Measure each gait's expected motion over primitives shorter than the library's, so the
    A* can run a gait for any of them, and write it as schema version 4; the gaits and switch
    table are copied unchanged."""
    durations_s = None if durations is None else _durations(durations)
    lib = api.add_short_primitives(
        library_path, out_path, durations_s=durations_s, robot=robot_name, **options
    )
    s = lib.short_primitives
    click.echo(
        f"wrote {out_path}: {len(lib.gaits)} gaits × {len(s.durations_s)} short durations "
        f"({', '.join(f'{d:g}' for d in s.durations_s)} s) besides "
        f"{lib.primitive_duration_s:g} s, {s.n_simulated} rollouts"
    )


def _durations(text: str) -> list[float]:
    try:
        return [float(part) for part in text.split(",")]
    except ValueError:
        raise InputError(
            f"durations: expected seconds separated by commas (e.g. 0.24,0.5), got {text!r}",
            parameter="durations",
        ) from None


@library.command("export-archive")
@click.argument("run_dir", metavar="RUN_DIR")
@click.option("--out", "out_path", required=True, help="The archive JSON to write.")
def export_archive(run_dir: str, out_path: str) -> None:
    """Write the builder's archive of a run: every evaluated gait with its CPG parameters,
    measured velocity and yaw rate, stability and expected motion per primitive."""
    archive = api.export_archive(run_dir, out_path)
    n_stable = int(archive.stable().sum())
    click.echo(f"wrote {out_path}: {len(archive)} evaluated gaits, {n_stable} stable")


@library.command("score")
@click.argument("library_path", metavar="LIB")
@click.argument("scenarios", nargs=-1, metavar="[SCENARIO]...")
@click.option(
    "--suite", "suites", multiple=True, metavar="DIR|SCENARIO",
    help="A suite folder (its suite.yaml, else its *.yaml) or a scenario file; repeatable.",
)  # fmt: skip
@click.option("--out", "out_dir", default=None, help="Write score.csv and score.md here.")
@click.option("--planner", default=None, cls=RegistryHelp, help_of=planner_choices)
@click.option(
    "--time-limit", "time_limit_s", type=float, default=None,
    help="Planning time limit per scenario, s [default: the scenario's].",
)  # fmt: skip
@seed_option(default=None, help="Overrides each scenario's seed.")
@click.option(
    "--execute", default="open-loop", show_default=True, cls=RegistryHelp, help_of=executor_choices
)
@click.option("--disturb", default=None, help="Execution world: a preset or a disturbance YAML.")
@click.option("--draws", type=int, default=1, show_default=True, help="Disturbance draws.")
@click.option(
    "--clearance", "clearance_m", type=float, default=0.0, show_default=True,
    help="Plan this far (m) from the obstacles.",
)  # fmt: skip
@click.option(
    "--failure-penalty", "failure_penalty_s", type=float, default=None,
    help="Seconds a missed goal counts [default: 2 × the scenario's time limit].",
)  # fmt: skip
@click.option(
    "--allow-world-mismatch", is_flag=True,
    help="Plan with a library learned in another world than a scenario's.",
)  # fmt: skip
def score(
    library_path: str, scenarios: tuple[str, ...], suites: tuple[str, ...], **options
) -> None:
    """Solve and execute every scenario of a suite with a library: per scenario success,
    executed time to goal, nodes, propagations and planning wall time, and the mean executed
    time to goal with each missed goal at a penalty (exit 0 when scored, missed goals
    included; 1 on bad input)."""

    def done(k: int, n: int, s) -> None:
        time = "missed" if s.time_to_goal_s is None else f"{s.time_to_goal_s:.2f} s"
        click.echo(
            f"[{k}/{n}] {s.scenario}: {s.status}, reached {s.reached}/{s.draws}, {time}, "
            f"{s.nodes_expanded} nodes, {s.physics_propagations} propagations, "
            f"{s.wall_time_s:.1f} s wall",
            err=True,
        )

    result = api.score_library(library_path, [*suites, *scenarios], on_done=done, **options)
    click.echo(result.markdown())
