"""Optimizer comparison (thesis §5.1, Fig. 5.1): every (method, trial) as a resumable build.

Each pair is an ordinary `BuildSession` with its own run store under ``DIR/runs/<method>-t<k>``,
so an interrupted experiment resumes where it stopped (finished pairs are skipped, a half-done
pair continues from its store), and rerunning with a larger budget extends every pair (the
session's budget rule: never lower). Seeds are distinct per pair: seed + trial·n_methods + m.
`write_outputs` turns the pairs' series into the tidy CSV, the figure and the summary.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

from gaitplan.compare.report import plot, summary_markdown, write_tidy_csv
from gaitplan.errors import InputError
from gaitplan.files import write_atomic
from gaitplan.learn import BuildSession, EvaluatorFactory, make_executor
from gaitplan.learn.loop import SERIES_FILE
from gaitplan.learn.methods import METHODS, MethodOptions
from gaitplan.library import load_library
from gaitplan.robots import get_robot


@dataclass(frozen=True)
class Pair:
    method: str
    trial: int
    seed: int

    @property
    def name(self) -> str:
        return f"{self.method}-t{self.trial}"


def make_pairs(methods: list[str], trials: int, seed: int) -> list[Pair]:
    return [
        Pair(m, t, seed + t * len(methods) + i)
        for t in range(trials)
        for i, m in enumerate(methods)
    ]


def check_methods(methods: list[str]) -> None:
    """InputError (parameter `methods`) for an unknown or repeated method."""
    for m in methods:
        if m not in METHODS:
            raise InputError(
                f"methods: unknown method {m!r}; expected one of {', '.join(METHODS)}",
                parameter="methods",
            )
    if len(set(methods)) != len(methods):
        raise InputError(
            f"methods: {','.join(methods)!r} names a method twice", parameter="methods"
        )


def run_experiment(
    robot: str,
    methods: list[str],
    trials: int,
    budget: int,
    out_dir: Path,
    workers: int | None = None,
    seed: int = 0,
    bar=None,
    options: MethodOptions | None = None,
) -> list[Pair]:
    """Run (or resume) every pair on one local executor; `bar(done, pair, rate)` shows progress.

    `options` overrides the methods' defaults (for ablations, e.g. tools/experiments/compare_snake7_variants/boknn_variants.py).
    """
    check_methods(methods)
    get_robot(robot)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    pairs = make_pairs(methods, trials, seed)
    with make_executor("local", EvaluatorFactory(robot), workers) as executor:
        for i, pair in enumerate(pairs):
            run_dir = out_dir / "runs" / pair.name
            with BuildSession.open(
                run_dir,
                robot,
                pair.method,
                budget,
                seed=pair.seed,
                options=options,
                executor=executor,
            ) as session:
                if not session.finished:
                    session.run(_pair_progress(bar, i * budget, pair))
    return pairs


def _pair_progress(bar, base: int, pair: Pair):
    """A build's progress callback -> `bar(done, pair, rate)` over the whole experiment."""
    if bar is None:
        return None
    return lambda done, rate, best: bar(base + done, pair.name, rate)


def write_outputs(
    robot: str, methods: list[str], trials: int, budget: int, out_dir: Path, pairs: list[Pair]
) -> str:
    """best_per_bin.csv, compare.png and summary.md in `out_dir`; returns the summary."""
    spec = get_robot(robot)
    out_dir = Path(out_dir)
    rows = read_series(out_dir, pairs)
    write_tidy_csv(rows, out_dir / "best_per_bin.csv")
    title = f"{robot}: {', '.join(methods)}; {trials} trials x {budget} evaluations"
    plot(rows, spec.n_bins, spec.yaw_rate_bin_edges_deg_s, out_dir / "compare.png", title)
    summary = summary_markdown(rows, spec.n_bins, title)
    write_atomic(out_dir / "summary.md", summary)
    return summary


def read_series(out_dir: Path, pairs: list[Pair]) -> list[dict]:
    """Tidy rows (method, trial, evaluations, bin, best_velocity_m_s; '' = nothing found yet)."""
    rows = []
    for pair in pairs:
        path = out_dir / "runs" / pair.name / SERIES_FILE
        with path.open() as f:
            for record in csv.DictReader(f):
                for key, value in record.items():
                    if key.startswith("bin_"):
                        rows.append(
                            {
                                "method": pair.method,
                                "trial": pair.trial,
                                "evaluations": int(record["evaluations"]),
                                "bin": int(key[4:]),
                                "best_velocity_m_s": value,
                            }
                        )
        load_library(out_dir / "runs" / pair.name / "library.json")  # every pair ended valid
    return rows
