"""The CLI's shared parts: one error policy for every command and the option factories.

Every bad input — click's own usage errors, a `GaitplanError`, a path the OS refuses — becomes
one line on stderr and exit code 1; a `GaitplanWarning` one line on stderr. Exit 2 is left to
the commands for "no plan / goal missed". Range checks live in `gaitplan.checks` and run in the
API functions, so the CLI and Python callers get the same messages; an error's parameter
(``time_limit_s``) is printed as the running command's flag (``--time-limit``).
"""

from __future__ import annotations

import math
import re
import sys
import time
import warnings

import click

from gaitplan.errors import GaitplanError, GaitplanWarning
from gaitplan.files import command_inputs, short

__all__ = [
    "RegistryHelp",
    "default_time_limit_s",
    "executor_choices",
    "method_choices",
    "method_options_help",
    "planner_choices",
    "GaitplanGroup",
    "LazyProgress",
    "PlannerCommand",
    "ParamOverrides",
    "executor_options",
    "out_dir_option",
    "require_switches_option",
    "robot_option",
    "seed_option",
    "switch_bar",
    "workers_option",
    "world_option",
]


class RegistryHelp(click.Option):
    """An option whose help lists a registry's entries, read when help is shown (so the
    registry's module is imported only then): ``help_of`` returns the text."""

    def __init__(self, *args, help_of, **kwargs):
        super().__init__(*args, **kwargs)
        self.help_of = help_of

    def get_help_record(self, ctx):
        self.help = self.help_of()
        return super().get_help_record(ctx)


def default_time_limit_s() -> float:
    from gaitplan.plan.planners import DEFAULT_TIME_LIMIT_S

    return DEFAULT_TIME_LIMIT_S


def planner_choices() -> str:
    from gaitplan.plan.planners import planner_help

    return f"Planner, one of: {planner_help()}."


def executor_choices() -> str:
    from gaitplan.plan.executors import executor_help

    return f"Executor, one of: {executor_help()}."


def method_choices() -> str:
    from gaitplan.learn.registry import method_help

    return f"Method, one of: {method_help()}."


def method_options_help() -> str:
    from gaitplan.learn.registry import method_options_help as knobs

    return f"The method's own knobs, NAME=VALUE,... (stored with the run); defaults: {knobs()}."


def _flag_of(ctx: click.Context, parameter: str) -> str:
    """The command's option for a library parameter (``run_dir`` -> ``--run-dir``)."""
    dashed = "--" + parameter.replace("_", "-")
    for option in ctx.command.params:
        if isinstance(option, click.Option) and (
            option.name == parameter or dashed in option.opts or f"-{parameter}" in option.opts
        ):
            return option.opts[0]
        if isinstance(option, click.Argument) and option.name == parameter:
            return option.human_readable_name
    return dashed


def error_text(ctx: click.Context, exc: GaitplanError) -> str:
    """The message, with the parameter it names (`InputError.parameter`) as the flag."""
    text = str(exc)
    parameter = getattr(exc, "parameter", None)
    if parameter is None:
        return text
    flag = _flag_of(ctx, parameter)
    if re.match(rf"{re.escape(parameter)}\b", text):
        return flag + text[len(parameter) :]
    return f"{flag}: {text}"


def _fail(text: str) -> None:
    click.echo(f"error: {' '.join(text.split())}", err=True)
    sys.exit(1)


class GaitplanCommand(click.Command):
    """A command whose errors are one line and exit 1, and whose warnings are one line."""

    def invoke(self, ctx: click.Context):
        with warnings.catch_warnings():
            warnings.simplefilter("always", GaitplanWarning)
            previous = warnings.showwarning
            warnings.showwarning = _show_warning(previous)
            try:
                with command_inputs():  # every file the command reads is an input
                    return super().invoke(ctx)
            except KeyboardInterrupt:  # before click's own handler prints a blank line
                _fail("aborted")
            except GaitplanError as exc:
                _fail(error_text(ctx, exc))
            except OSError as exc:  # a path the checks at the door could not foresee
                where = f"{exc.filename}: " if exc.filename else ""
                _fail(f"{where}{exc.strerror or exc}")


class PlannerCommand(GaitplanCommand):
    """A command that also takes every planner's knobs as ``--flags``, generated from the
    planner registry's declarations (`gaitplan.plan.planners.OPTIONS`) the first time the
    command parses or shows help, so the registry is imported only then; each flag's value
    (None when not given) goes to the command by the knob's name."""

    _knobs_added = False

    def get_params(self, ctx: click.Context) -> list[click.Parameter]:
        if not self._knobs_added:
            from gaitplan.plan.planners import OPTIONS, option_help

            self.params += [
                click.Option([o.flag, o.name], type=o.kind, default=None, help=option_help(o))
                for o in OPTIONS.values()
            ]
            self._knobs_added = True
        return super().get_params(ctx)


class GaitplanGroup(click.Group):
    """The `gaitplan` group: usage errors are input errors too (one line, exit 1)."""

    command_class = GaitplanCommand

    def main(self, args=None, prog_name=None, complete_var=None, standalone_mode=True, **extra):
        try:
            value = super().main(args, prog_name, complete_var, standalone_mode=False, **extra)
        except click.UsageError as exc:
            where = exc.ctx.command_path if exc.ctx is not None else "gaitplan"
            _fail(f"{where}: {exc.format_message()} (see {where} --help)")
        except click.Abort:
            _fail("aborted")
        sys.exit(value if isinstance(value, int) else 0)


class LazyProgress:
    """A rich progress bar on stderr that appears with its first update, so a bad input's
    one-line error is never preceded by an empty bar."""

    def __init__(self, *columns, **fields):
        from rich.console import Console
        from rich.progress import Progress

        self._progress = Progress(*columns, console=Console(file=sys.stderr))
        self._task = self._progress.add_task("", total=None, **fields)
        self._started = False

    def __enter__(self) -> LazyProgress:
        return self

    def __exit__(self, *exc) -> None:
        if self._started:  # a bar never shown prints nothing (not even a line end)
            self._progress.stop()

    started_at: float | None = None  # time.monotonic() of the first update

    def update(self, **fields) -> None:
        if self.started_at is None:
            self.started_at = time.monotonic()
        if not self._started:
            self._progress.start()
            self._started = True
        self._progress.update(self._task, **fields)

    def elapsed_s(self) -> float | None:
        """Seconds since the first update (None: it never had one)."""
        return None if self.started_at is None else time.monotonic() - self.started_at

    def count(self, done: int, total: int) -> None:
        """``progress(done, total)`` callbacks: the bar at `done` of `total`."""
        self.update(completed=done, total=total)

    def note(self, done: int, total: int) -> None:
        """A ``progress(done, total)`` callback that only times (--quiet: no bar)."""
        if self.started_at is None:
            self.started_at = time.monotonic()


def switch_bar() -> LazyProgress:
    """The bar of a switch-table computation (`gaitplan.library.switch`), one step per gait."""
    from rich.progress import BarColumn, MofNCompleteColumn, TextColumn, TimeElapsedColumn

    return LazyProgress(
        TextColumn("switch table"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("gaits"),
        TimeElapsedColumn(),
        TextColumn("(--no-switches skips)"),
    )


def switch_time_text(library, elapsed_s: float | None) -> str | None:
    """The line after a build: what the switch table cost and how to skip it."""
    if library.switch is None or elapsed_s is None:
        return None
    return (
        f"switch table took {elapsed_s:.1f} s (--no-switches skips it; `gaitplan library "
        f"add-switches` adds it later)"
    )


def require_switches_option(fn):
    return click.option(
        "--require-switches",
        is_flag=True,
        help="Refuse a library without a gait-switch table (schema version 1).",
    )(fn)


def _show_warning(fallback):
    def show(message, category, filename, lineno, file=None, line=None):
        if issubclass(category, GaitplanWarning):
            click.echo(f"warning: {message}", err=True)
        else:
            fallback(message, category, filename, lineno, file, line)

    return show


class ParamOverrides(click.ParamType):
    """``nu=1.2,dphi=-0.5`` -> ``{"nu": 1.2, "dphi": -0.5}`` (finite numbers)."""

    name = "NAME=VALUE,..."

    def convert(self, value, param, ctx):
        if isinstance(value, dict):
            return value
        values: dict[str, float] = {}
        for item in value.split(","):
            name, sep, raw = (part.strip() for part in item.partition("="))
            if not sep or not name:
                self.fail(f"expected name=value, got {short(item)}", param, ctx)
            try:
                number = float(raw)
            except ValueError:
                number = math.nan
            if not math.isfinite(number):
                self.fail(f"{name} must be a finite number, got {short(raw)}", param, ctx)
            if name in values:
                self.fail(f"{name} is given twice", param, ctx)
            values[name] = number
        return values


def robot_option(default: str | None = "snake7", required: bool = False, help: str = ""):
    return click.option(
        "--robot", "robot_name", default=default, required=required, show_default=default is not None,
        help="A robot's name (gaitplan robots) or a robot file's path." + help,
    )  # fmt: skip


def seed_option(default: int | None = 0, help: str = "Seed."):
    return click.option(
        "--seed", type=int, default=default, show_default=default is not None, help=help
    )


def workers_option(default: int | None = None, help: str = "Parallel workers [default: cores]."):
    return click.option(
        "--workers", type=int, default=default, show_default=default is not None, help=help
    )


def world_option(help: str = "World: earth, moon, mars or a world YAML file [default: earth]."):
    return click.option("--world", default=None, help=help)


def out_dir_option(help: str):
    return click.option("--out", "out_dir", required=True, help=help)


def executor_options(fn):
    fn = click.option("--address", default=None, help="Ray cluster address (with --executor ray).")(
        fn
    )
    return click.option(
        "--executor", type=click.Choice(["local", "ray"]), default="local", show_default=True
    )(fn)
