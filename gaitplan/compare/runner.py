"""Optimizer comparison (thesis §5.1, Fig. 5.1): every (method, trial) as a resumable build.

Each pair is an ordinary library build with its own run store under ``DIR/runs/<method>-t<k>``,
so an interrupted experiment resumes where it stopped (finished pairs are skipped, a half-done
pair continues from its store), and rerunning with a larger budget extends every pair. Seeds are distinct per pair: seed + trial·n_methods + m.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

from gaitplan.errors import InputError
from gaitplan.learn import (
    BuildSettings,
    EvaluatorFactory,
    RunStore,
    make_executor,
    resume_settings,
    run_build,
    start_run,
)
from gaitplan.learn.loop import SERIES_FILE
from gaitplan.learn.methods import MethodOptions
from gaitplan.learn.store import DB_NAME
from gaitplan.library import load_library
from gaitplan.worlds import EARTH, World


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


class _PairProgress:
    """Adapter: a build's progress callbacks -> one bar over the whole experiment."""

    def __init__(self, bar, base: int, pair: Pair):
        self.bar, self.base, self.pair = bar, base, pair

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        pass

    def update(self, done: int, rate: float, velocities) -> None:
        if self.bar is not None:
            self.bar(self.base + done, self.pair.name, rate)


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
    world: World = EARTH,
) -> list[Pair]:
    """Run (or resume) every pair on one local executor; `bar(done, pair, rate)` shows progress.

    `options` overrides the methods' defaults (for ablations, e.g. tools/boknn_variants.py);
    every pair is learned in `world`.
    """
    options = options or MethodOptions()
    out_dir.mkdir(parents=True, exist_ok=True)
    pairs = make_pairs(methods, trials, seed)
    executor = make_executor("local", EvaluatorFactory(robot, world), workers)
    try:
        for i, pair in enumerate(pairs):
            run_dir = out_dir / "runs" / pair.name
            library = run_dir / "library.json"
            if (run_dir / DB_NAME).exists():
                store = RunStore.open(run_dir)
                stored = resume_settings(store)
                if stored.budget > budget:
                    store.close()
                    raise InputError(
                        f"{run_dir}: this experiment was run with --budget {stored.budget}; "
                        f"a resumed experiment can keep or raise it, not lower it to {budget}"
                    )
                if stored.options != options:
                    store.close()
                    raise InputError(
                        f"{run_dir}: this pair was run with other method options "
                        f"({stored.options}); use another --out for a variant"
                    )
                if stored.world != world:
                    store.close()
                    raise InputError(
                        f"{run_dir}: this pair was learned in world {stored.world.name} "
                        f"({stored.world.world_hash()}), not {world.name}; use another --out"
                    )
                if store.count() >= budget and library.exists():
                    store.close()
                    continue
            else:
                settings = BuildSettings(
                    robot, pair.method, budget, pair.seed, str(library), options, world
                )
                store = start_run(settings, run_dir)
            base = i * budget
            run_build(
                store,
                executor,
                progress_factory=lambda total, done, b=base, p=pair: _PairProgress(bar, b, p),
                budget=budget,
            )
            store.close()
    finally:
        executor.close()
    return pairs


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
