"""Progress display of a build: evaluations done, evaluations/s, best velocity per bin."""

from __future__ import annotations

import sys

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn


def format_best(velocities: list[float | None]) -> str:
    """'0.61 0.70 - 0.55 …': best m/s per bin, '-' for an empty bin."""
    return " ".join("-" if v is None else f"{v:.2f}" for v in velocities)


class RichProgress:
    """A rich progress bar on stderr; `update(done, total, rate, best)` follows a build."""

    def __init__(self, total: int | None = None, done: int = 0, description: str = "build"):
        self.total = total
        self._progress = Progress(
            TextColumn("{task.description}"),
            BarColumn(),
            MofNCompleteColumn(),
            TextColumn("{task.fields[rate]:.1f} eval/s"),
            TimeElapsedColumn(),
            TextColumn("best m/s per bin: {task.fields[best]}"),
            console=Console(file=sys.stderr),
        )
        self._task = self._progress.add_task(
            description, total=total, completed=done, rate=0.0, best=""
        )
        self._started = False

    def __enter__(self):
        return self  # the bar appears with the first update, after the inputs were checked

    def __exit__(self, *exc) -> None:
        if self._started:  # a bar never shown prints nothing (a bad input's error stays 1 line)
            self._progress.stop()

    def update(self, done: int, total: int, rate: float, velocities: list[float | None]) -> None:
        if not self._started:
            self._progress.start()
            self._started = True
        self._progress.update(
            self._task, completed=done, total=total, rate=rate, best=format_best(velocities)
        )
