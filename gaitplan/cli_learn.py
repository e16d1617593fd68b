"""`gaitplan build-library`, `compare` and `sample`: the commands that learn or sample gaits
(registered on `gaitplan.cli.main`; the same rules: parse, call one `gaitplan.api` function,
print)."""

from __future__ import annotations

from pathlib import Path

import click

from gaitplan import api
from gaitplan.cli_options import (
    GaitplanCommand,
    LazyProgress,
    ParamOverrides,
    RegistryHelp,
    executor_options,
    method_choices,
    method_options_help,
    out_dir_option,
    robot_option,
    seed_option,
    switch_bar,
    switch_time_text,
    workers_option,
    world_option,
)


@click.command("build-library", cls=GaitplanCommand)
@robot_option(default=None, help=" [default: snake7; a resumed run: its own]")
@click.option("--method", default=None, cls=RegistryHelp, help_of=method_choices)
@click.option(
    "--method-options", type=ParamOverrides(), default=None, cls=RegistryHelp,
    help_of=method_options_help,
)  # fmt: skip
@click.option(
    "--budget", type=int, default=None, help="Evaluations in total [required unless --resume]."
)
@workers_option(help="Concurrent evaluations [default: cores; a resumed run: its own].")
@seed_option(default=None, help="Run seed [default: 0].")
@click.option("--out", default=None, help="Library JSON [default: RUN_DIR/library.json].")
@click.option(
    "--run-dir", default=None, help="Run directory [default: runs/ROBOT_METHOD_sSEED_TIME]."
)
@click.option("--resume", default=None, help="Continue the run in this directory.")
@click.option("--switches/--no-switches", default=True, help="Simulate the gait-switch table.")
@click.option(
    "--archive-out", default=None, help="Also write every evaluated gait here (archive JSON)."
)
@executor_options
@world_option(
    "Where the gaits are learned: earth, moon, mars or a world YAML file [default: earth]."
)
@click.option("--quiet", is_flag=True, help="No progress bar.")
def build_library(robot_name, quiet, **options) -> None:
    """Build a gait library: one fastest stable gait per yaw-rate bin."""
    from gaitplan.learn.progress import RichProgress
    from gaitplan.library.table import library_table

    switches = switch_bar()
    if quiet:
        report = api.build_library(robot_name, switch_progress=switches.note, **options)
    else:
        with RichProgress(description="evaluations") as bar, switches:
            report = api.build_library(
                robot_name, progress=bar.update, switch_progress=switches.count, **options
            )
    click.echo(report.summary())
    if options.get("archive_out") is not None:
        click.echo(f"wrote the archive of every evaluated gait to {options['archive_out']}")
    if (line := switch_time_text(report.library, switches.elapsed_s())) is not None:
        click.echo(line)
    click.echo(library_table(report.library))


@click.command(cls=GaitplanCommand)
@robot_option()
@click.option(
    "--methods", default="mc,knn,bo,boknn", show_default=True, cls=RegistryHelp,
    help_of=lambda: "Comma list. " + method_choices(),
)  # fmt: skip
@click.option("--trials", type=int, default=10, show_default=True)
@click.option("--first-trial", type=int, default=0, help="Run trials K..TRIALS-1 only [0].")
@click.option(
    "--budget", type=int, required=True, help="Evaluations per (method, trial); larger extends."
)
@workers_option(help="Parallel evaluations, shared by concurrent pairs [default: cores].")
@executor_options
@seed_option()
@out_dir_option("Output folder (re-run to resume).")
@world_option()
def compare(robot_name, methods, trials, budget, out_dir, **options) -> None:
    """Compare library-building methods over trials (thesis Fig. 5.1): CSV, PNG, markdown."""
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    columns = (TextColumn("compare"), BarColumn(), MofNCompleteColumn(),
               TextColumn("{task.fields[pair]} {task.fields[rate]:.1f} eval/s"), TimeElapsedColumn(),
               TextColumn("ETA"), TimeRemainingColumn())  # fmt: skip
    with LazyProgress(*columns, pair="", rate=0.0) as bar:
        summary = api.compare_methods(
            robot_name, methods, trials, budget, out_dir,
            progress=lambda done, total, pair, rate: bar.update(completed=done, total=total, pair=pair, rate=rate),
            **options,
        )  # fmt: skip
    click.echo(summary)


@click.command(cls=GaitplanCommand)
@robot_option(default=None, required=True)
@click.option("-n", "n_samples", type=int, default=20000, show_default=True, help="Samples.")
@seed_option(help="Seed of the sample set.")
@out_dir_option("Folder.")
@workers_option(default=2, help="Worker processes.")
@executor_options
@world_option()
def sample(robot_name: str, n_samples: int, seed: int, out_dir: str, **options) -> None:
    """Evaluate N uniform random gaits (resumable); write CSV, summary and scatter plot."""
    from rich.progress import BarColumn, MofNCompleteColumn, TimeElapsedColumn

    with LazyProgress(BarColumn(), MofNCompleteColumn(), TimeElapsedColumn()) as bar:
        summary = api.sample(
            robot_name, n_samples, out_dir, seed=seed,
            progress=lambda done, total: bar.update(completed=done, total=total), **options,
        )  # fmt: skip
    click.echo(
        f"{summary['n_samples']} samples: {100 * summary['unstable_fraction']:.1f} % unstable; "
        "per bin: " + ", ".join(str(b["count"]) for b in summary["per_bin"])
    )
    click.echo(f"wrote {Path(out_dir) / 'samples.csv'}, summary.json, summary.md, scatter.png")
