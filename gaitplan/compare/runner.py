"""Optimizer comparison (thesis §5.1, Fig. 5.1): every (method, trial) as a resumable build.

Each pair is an ordinary `BuildSession` with its own run store under ``DIR/runs/<method>-t<k>``,
so an interrupted experiment resumes where it stopped (finished pairs are skipped, a half-done
pair continues from its store), and rerunning with a larger budget extends every pair (the
session's budget rule: never lower). Seeds are distinct per pair: seed + trial·n_methods + m.

`run_experiment` runs the unfinished pairs concurrently: W workers (local processes or Ray
actors) are split into min(pairs, W) slots, each an asynchronous build on its own share of the
workers, taking the next pair when its build ends. A pair's budget and store are its own, so the
results do not depend on how many pairs ran at once (with one worker per slot every build is
sequential and the same on every executor). A call whose worker died is retried by the pool;
each pair's store counts those retries in its meta ``worker_retries``.
`write_outputs` turns the pairs' series into the tidy CSV, the figure and the summary.
"""

from __future__ import annotations

import csv
import io
import os
import threading
from collections import deque
from dataclasses import dataclass
from pathlib import Path

from gaitplan.compare.report import plot, summary_markdown, write_tidy_csv
from gaitplan.errors import InputError
from gaitplan.files import read_text, write_atomic
from gaitplan.learn import BuildSession, EvaluatorFactory, make_executor
from gaitplan.learn.loop import SERIES_FILE
from gaitplan.learn.optimizer import MethodOptions
from gaitplan.learn.registry import METHODS
from gaitplan.learn.store import DB_NAME, RunStore
from gaitplan.library import load_library
from gaitplan.robots import get_robot
from gaitplan.workers import ray_cpus, ray_session
from gaitplan.worlds import EARTH, World


@dataclass(frozen=True)
class Pair:
    method: str
    trial: int
    seed: int

    @property
    def name(self) -> str:
        return f"{self.method}-t{self.trial}"


def make_pairs(methods: list[str], trials: int, seed: int, first_trial: int = 0) -> list[Pair]:
    """Trials `first_trial` .. `trials` - 1 of every method; a pair's seed depends on its trial
    alone, so trials run in separate commands (or on separate machines) equal one run's."""
    return [
        Pair(m, t, seed + t * len(methods) + i)
        for t in range(first_trial, trials)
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
    executor: str = "local",
    address: str | None = None,
    world: World = EARTH,
    first_trial: int = 0,
) -> list[Pair]:
    """Run (or resume) every pair (trials `first_trial` .. `trials` - 1), concurrently on
    `workers` workers (default: every core, or every CPU of the Ray cluster) of the `executor`
    (``local``, or ``ray`` at `address`).

    `bar(done, pair, rate)` shows progress: evaluations done over all pairs, the pair that last
    reported (``name done/budget``) and the evaluations per second of all running pairs.
    `options` overrides the methods' defaults (for ablations, e.g. tools/experiments/compare_snake7_variants/boknn_variants.py):
    the `Options` of every method given (each method declares its own).
    Every pair is learned in `world`.
    """
    check_methods(methods)
    robot = get_robot(robot).reference  # a file robot's path: what the workers resolve
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    pairs = make_pairs(methods, trials, seed, first_trial)
    with ray_session(executor, address):
        if workers is None:
            workers = ray_cpus() if executor == "ray" else (os.cpu_count() or 1)
        n_slots = min(len(pairs), workers)
        shares = [workers // n_slots + (i < workers % n_slots) for i in range(n_slots)]
        progress = _Progress(bar, {p.name: _stored(out_dir / "runs" / p.name) for p in pairs})
        queue = deque(pairs)  # a finished pair is opened (its settings checked) and skipped
        slots = [
            _Slot(robot, budget, out_dir, options, executor, address, share, queue, progress, world)
            for share in shares
        ]
        _run_slots(slots)
    return pairs


def _stored(run_dir: Path) -> int:
    if not (run_dir / DB_NAME).exists():
        return 0
    store = RunStore.open(run_dir)
    try:
        return store.count()
    finally:
        store.close()


class _Progress:
    """Evaluations done per pair and the latest rate of each running pair -> `bar`."""

    def __init__(self, bar, done: dict[str, int]):
        self._bar = bar
        self._done = done
        self._rates: dict[str, float] = {}
        self._lock = threading.Lock()

    def callback(self, pair: Pair, budget: int):
        if self._bar is None:
            return None

        def report(done: int, rate: float, best) -> None:
            with self._lock:
                self._done[pair.name] = done
                self._rates[pair.name] = rate
                total = sum(self._done.values())
                self._bar(total, f"{pair.name} {done}/{budget}", sum(self._rates.values()))

        return report

    def ended(self, pair: Pair) -> None:
        with self._lock:
            self._rates.pop(pair.name, None)


@dataclass
class _Slot:
    """One concurrent build at a time on its own `share` of workers, pairs taken from `queue`."""

    robot: str
    budget: int
    out_dir: Path
    options: MethodOptions | None
    executor: str
    address: str | None
    share: int
    queue: deque
    progress: _Progress
    world: World = EARTH
    error: BaseException | None = None

    def run(self) -> None:
        try:
            with make_executor(
                self.executor, EvaluatorFactory(self.robot, self.world), self.share, self.address
            ) as pool:
                while True:
                    try:
                        pair = self.queue.popleft()  # atomic: slots share the queue
                    except IndexError:
                        return
                    self._run_pair(pair, pool)
        except BaseException as exc:  # raised in the driver's thread by `_run_slots`
            self.error = exc
            self.queue.clear()  # the other slots finish their pair and stop

    def _run_pair(self, pair: Pair, pool) -> None:
        with BuildSession.open(
            self.out_dir / "runs" / pair.name,
            self.robot,
            pair.method,
            self.budget,
            seed=pair.seed,
            options=self.options,
            executor=pool,
            world=self.world,
        ) as session:
            if not session.finished:
                retried_before = pool.pool.n_retried
                try:
                    session.run(self.progress.callback(pair, self.budget))
                finally:
                    retries = pool.pool.n_retried - retried_before
                    stored = session.store.meta().get("worker_retries", 0)
                    session.store.set_meta("worker_retries", stored + retries)
                    self.progress.ended(pair)


def _run_slots(slots: list[_Slot]) -> None:
    """Each slot in a thread of its own (the work is in the workers); the first error is raised."""
    threads = [threading.Thread(target=slot.run, daemon=True) for slot in slots]
    for thread in threads:
        thread.start()
    for thread in threads:
        while thread.is_alive():
            thread.join(0.5)  # a short join keeps Ctrl-C reaching the driver
    for slot in slots:
        if slot.error is not None:
            raise slot.error


def write_outputs(
    robot: str, methods: list[str], budget: int, out_dir: Path, pairs: list[Pair]
) -> str:
    """best_per_bin.csv, compare.png and summary.md in `out_dir`; returns the summary."""
    spec = get_robot(robot)
    out_dir = Path(out_dir)
    rows = read_series(out_dir, pairs)
    write_tidy_csv(rows, out_dir / "best_per_bin.csv")
    run = sorted({p.trial for p in pairs})  # trials first_trial .. trials - 1
    label = f"{len(run)} trials" if run[0] == 0 else f"trials {run[0]}-{run[-1]}"
    title = f"{robot}: {', '.join(methods)}; {label} x {budget} evaluations"
    labels = [spec.bin_label(k) for k in range(spec.n_bins)]
    plot(rows, spec.n_bins, labels, out_dir / "compare.png", title)
    summary = summary_markdown(rows, spec.n_bins, title)
    write_atomic(out_dir / "summary.md", summary)
    return summary


def read_series(out_dir: Path, pairs: list[Pair]) -> list[dict]:
    """Tidy rows (method, trial, evaluations, bin, best_velocity_m_s; '' = nothing found yet)."""
    rows = []
    for pair in pairs:
        path = out_dir / "runs" / pair.name / SERIES_FILE
        with io.StringIO(read_text(path, is_input=False), newline="") as f:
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
