"""A library's planning score: every scenario of a suite solved and executed with it.

A suite is scenario files, or a folder: the files its ``suite.yaml`` lists (``scenarios:``, paths
relative to it), else every ``*.yaml`` in it. Per scenario the score keeps the planner's status,
nodes expanded, physics propagations and planning wall time, and per execution draw whether the
executed robot reached the goal (before any collision) and when. The summary number is the mean
over scenarios of the scenario's mean over draws of the executed time to goal (s), a draw that
missed the goal counted at the failure penalty: `PENALTY_TIME_LIMITS` × the scenario's planning
time limit (600 s for the shipped scenarios' 300 s, more than any plan they hold takes to run),
or a fixed number of seconds when one is given. Lower is better; the number of goals reached is
reported next to it.
"""

from __future__ import annotations

import csv
import io
import os
from collections.abc import Sequence
from dataclasses import dataclass, fields
from pathlib import Path

from gaitplan.errors import InputError
from gaitplan.files import load_yaml, write_atomic
from gaitplan.plan.result import PlanResult

__all__ = [
    "PENALTY_TIME_LIMITS",
    "SUITE_FILE",
    "LibraryScore",
    "ScenarioScore",
    "scenario_score",
    "suite_scenarios",
]

SUITE_FILE = "suite.yaml"
PENALTY_TIME_LIMITS = 2.0  # a missed goal counts this many times the scenario's time limit, s


@dataclass(frozen=True)
class ScenarioScore:
    """One scenario solved and executed with the library (times in s)."""

    scenario: str
    path: str
    status: str  # the planner's: solved | failed | timeout
    draws: int
    reached: int  # draws whose executed robot reached the goal before any collision
    collided: int
    time_to_goal_s: float | None  # mean over the draws that reached the goal
    planned_s: float  # the plan's duration (0 without a plan)
    penalty_s: float  # what a missed draw counts
    score_s: float  # mean over draws: time to goal, or the penalty
    nodes_expanded: int
    physics_propagations: int
    wall_time_s: float  # planning
    time_limit_s: float  # planning

    @property
    def solved(self) -> bool:
        """Every draw reached the goal."""
        return self.reached == self.draws > 0


COLUMNS = tuple(f.name for f in fields(ScenarioScore))


@dataclass(frozen=True)
class LibraryScore:
    """A library's scores on a suite, and the summary: `mean_score_s` (lower is better)."""

    library: str
    scores: tuple[ScenarioScore, ...]
    penalty: str  # how a missed goal is counted, in words
    executor: str = "open-loop"
    disturbance: str | None = None

    @property
    def goals_reached(self) -> int:
        return sum(s.solved for s in self.scores)

    @property
    def mean_score_s(self) -> float:
        return sum(s.score_s for s in self.scores) / len(self.scores)

    def summary(self) -> str:
        return (
            f"{self.library}: {self.goals_reached} of {len(self.scores)} goals reached; mean "
            f"executed time to goal {self.mean_score_s:.2f} s ({self.penalty})"
        )

    def csv(self) -> str:
        buffer = io.StringIO()
        writer = csv.DictWriter(buffer, fieldnames=COLUMNS, lineterminator="\n")
        writer.writeheader()
        for s in self.scores:
            writer.writerow({k: "" if v is None else v for k, v in s.__dict__.items()})
        return buffer.getvalue()

    def markdown(self) -> str:
        dist = self.disturbance or "none"
        lines = [
            f"# Planning score of `{self.library}`",
            "",
            f"Executor {self.executor}, disturbance {dist}. **{self.summary()}**.",
            "",
            "| scenario | plan | reached | time to goal (s) | scored (s) | planned (s) | nodes "
            "| propagations | planning wall (s) |",
            "|---|---|---|---|---|---|---|---|---|",
        ]
        for s in self.scores:
            time = "–" if s.time_to_goal_s is None else f"{s.time_to_goal_s:.2f}"
            lines.append(
                f"| {s.scenario} | {s.status} | {s.reached}/{s.draws} | {time} | {s.score_s:.2f} "
                f"| {s.planned_s:.1f} | {s.nodes_expanded} | {s.physics_propagations} "
                f"| {s.wall_time_s:.1f} |"
            )
        return "\n".join(lines) + "\n"

    def write(self, out_dir: Path) -> None:
        """``score.csv`` (one row per scenario) and ``score.md`` in `out_dir`, atomically."""
        out_dir.mkdir(parents=True, exist_ok=True)
        write_atomic(out_dir / "score.csv", self.csv())
        write_atomic(out_dir / "score.md", self.markdown())


def scenario_score(
    result: PlanResult, path: str | Path, time_limit_s: float, penalty_s: float
) -> ScenarioScore:
    """The score of one solve's `result` (scenario file `path`), a miss counted at `penalty_s`."""
    runs = result.executions or (() if result.executed is None else (result.executed,))
    draws = max(1, len(runs))  # no plan: no execution, one missed draw
    times = [e.time_to_goal_s for e in runs if e.reached_goal]
    scored = times + [penalty_s] * (draws - len(times))
    return ScenarioScore(
        scenario=result.scenario,
        path=str(path),
        status=result.status,
        draws=draws,
        reached=len(times),
        collided=sum(e.collided for e in runs),
        time_to_goal_s=sum(times) / len(times) if times else None,
        planned_s=sum(d for _, d in result.plan),
        penalty_s=penalty_s,
        score_s=sum(scored) / draws,
        nodes_expanded=result.nodes_expanded,
        physics_propagations=result.physics_propagations,
        wall_time_s=result.wall_time_s,
        time_limit_s=time_limit_s,
    )


def suite_scenarios(suite: str | Path | Sequence[str | Path]) -> list[Path]:
    """The scenario files of `suite` (files, folders, or a mix; see the module docstring), in
    order, each once; InputError naming ``suite`` for a missing path or an empty suite."""
    entries = [suite] if isinstance(suite, str | Path) else list(suite)
    if not entries:
        raise InputError("suite: give a suite folder or at least one scenario file", "suite")
    paths: list[Path] = []
    for entry in entries:
        entry = Path(entry)
        if entry.is_dir():
            paths += _folder(entry)
        elif entry.is_file():
            paths.append(entry)
        else:
            raise InputError(f"suite {entry}: no such scenario file or suite folder", "suite")
    unique = list(dict.fromkeys(paths))
    if not unique:
        raise InputError(f"suite {entries[0]}: holds no scenario (*.yaml)", "suite")
    return unique


def _folder(folder: Path) -> list[Path]:
    listing = folder / SUITE_FILE
    if not listing.is_file():
        return sorted(p for p in folder.glob("*.yaml") if p.is_file())
    raw = load_yaml(listing)
    names = raw.get("scenarios") if isinstance(raw, dict) else None
    if not isinstance(names, list) or not names or not all(isinstance(n, str) for n in names):
        raise InputError(
            f"suite {listing}: scenarios must be a non-empty list of scenario paths", "suite"
        )
    paths = [Path(os.path.normpath(folder / n)) for n in names]
    for n, p in zip(names, paths):
        if not p.is_file():
            raise InputError(f"suite {listing}: scenario {n!r} is not a file", "suite")
    return paths
