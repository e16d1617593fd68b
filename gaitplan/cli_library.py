"""`gaitplan library …`: commands that rewrite a gait library (a small group of `gaitplan.cli`)."""

from __future__ import annotations

import click

from gaitplan import api
from gaitplan.cli_options import (
    GaitplanGroup,
    executor_options,
    robot_option,
    switch_bar,
    workers_option,
)


@click.group("library", cls=GaitplanGroup)
def library() -> None:
    """Rewrite gait libraries (gaitplan show prints one)."""


@library.command("add-switches")
@click.argument("library_path", metavar="IN.json")
@click.option("--out", "out_path", required=True, help="The version-2 library to write.")
@robot_option(default=None)
@workers_option(help="Parallel gaits [default: cores].")
@executor_options
def add_switches(library_path: str, out_path: str, robot_name: str | None, **options) -> None:
    """Simulate a library's gait-switch table (every ordered pair of gaits) and write it as
    schema version 2; the gaits are copied unchanged."""
    with switch_bar() as bar:
        lib = api.add_switches(
            library_path, out_path, robot=robot_name, progress=bar.count, **options
        )
    s = lib.switch
    click.echo(
        f"wrote {out_path}: switch table {len(lib.gaits)}×{len(lib.gaits)} from "
        f"{s.n_starts} start(s) × {s.n_snapshots} snapshots, {s.n_simulated} primitives "
        f"simulated, {s.n_dropped} diverged switches left out"
    )
