"""The asynchronous build loop: W workers, one budget, ask the next node whenever one frees.

The loop owns scheduling, the budget, the run store, the progress display and the best-per-bin
series; the methods only ask and tell. Node k of evaluation i is ``i mod n_nodes`` and all of
evaluation i's randomness comes from (seed, i), so with one worker a run's asks are a function
of (seed, budget) alone — and a resumed run replays the stored evaluations into a fresh optimizer
before asking again, which reproduces exactly the state the killed run had.
"""

from __future__ import annotations

import csv
import io
import os
import time
import warnings
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import sklearn
from threadpoolctl import threadpool_limits

import gaitplan
from gaitplan import checks
from gaitplan.errors import GaitplanWarning, InputError
from gaitplan.files import write_atomic
from gaitplan.learn.best import BestPerBin
from gaitplan.learn.executors import Finished, Job
from gaitplan.learn.optimizer import MethodOptions
from gaitplan.learn.registry import get_method, make_method
from gaitplan.learn.store import EvaluationRecord, RunStore
from gaitplan.library.format import GaitLibrary, Provenance
from gaitplan.robots import get_robot
from gaitplan.source import source_hash
from gaitplan.worlds import EARTH, World, world_from_record

SERIES_EVERY = 25  # the thesis records the best gait per objective every 25 evaluations
SERIES_FILE = "best_per_bin.csv"


@dataclass(frozen=True)
class BuildSettings:
    """What defines a run (stored in its database; a resumed run reuses them), checked here
    once: a known robot and method, a budget in [1, `checks.MAX_BUDGET`], a seed, and the
    method's own options (None: its defaults)."""

    robot: str
    method: str
    budget: int
    seed: int
    out: str
    options: MethodOptions | None = None  # the method's knobs (ablations change them)
    world: World = EARTH  # where the gaits are simulated (stored as its record)

    def __post_init__(self) -> None:
        get_robot(self.robot)
        kind = get_method(self.method).Options
        checks.count(self.budget, "budget", high=checks.MAX_BUDGET)
        checks.seed(self.seed)
        if self.options is None:
            object.__setattr__(self, "options", kind())
        elif type(self.options) is not kind:
            raise InputError(
                f"method_options of method {self.method} must be {kind.__name__}, got "
                f"{type(self.options).__name__}",
                parameter="method_options",
            )


@dataclass
class BuildReport:
    """What one session of a build did (a resumed run reports only its own session's work)."""

    library: GaitLibrary
    out: Path
    run_dir: Path
    n_workers: int
    n_replayed: int
    n_evaluated: int
    wall_time_s: float
    optimizer_time_s: float  # ask + tell: model fitting, candidate generation, acquisition
    scheduling_time_s: float  # store writes, executor hand-off, progress, series file
    simulation_time_s: float  # summed over workers
    in_flight_at_wait: list[int] = field(default_factory=list)  # pending jobs at each wait

    def summary(self) -> str:
        """One line: bins filled, evaluations, wall time, run directory, switch-table work."""
        lib = self.library
        switches = "none" if lib.switch is None else f"{lib.switch.n_simulated} primitives"
        return (
            f"wrote {self.out}: {len(lib.gaits)}/{lib.n_bins} bins, "
            f"{lib.provenance.evaluations_used} evaluations ({self.n_replayed} replayed), "
            f"{self.wall_time_s:.1f} s on {self.n_workers} workers; run dir {self.run_dir}; "
            f"switch table: {switches} simulated, outside the budget"
        )


class _Indices:
    """Evaluation indices below `budget` not yet stored, in order, made one at a time (a large
    budget costs no memory up front)."""

    def __init__(self, budget: int, stored: set[int]):
        self._left = (i for i in range(budget) if i not in stored)
        self._next = next(self._left, None)

    def __bool__(self) -> bool:
        return self._next is not None

    def popleft(self) -> int:
        index, self._next = self._next, next(self._left, None)
        return index


def evaluation_seed(run_seed: int, index: int) -> int:
    """Seed of the evaluator's perturbed start for evaluation `index` of a run."""
    return int(np.random.SeedSequence([run_seed, index]).generate_state(1)[0])


def ask_rng(run_seed: int, index: int) -> np.random.Generator:
    """The generator a node gets for evaluation `index` (independent of evaluation_seed)."""
    return np.random.default_rng(np.random.SeedSequence([run_seed, index, 1]))


def start_run(settings: BuildSettings, run_dir: str | Path) -> RunStore:
    """A new run directory holding an empty store with `settings`."""
    meta = asdict(settings)
    meta.update(
        options=settings.options.as_record(),
        world=settings.world.record(),
        model_hash=get_robot(settings.robot).model_hash(),
        gaitplan_version=gaitplan.__version__,
        code_hash=source_hash(),
        code_changes=[],
        created_at=time.time(),
        elapsed_s=0.0,
        run_dir=os.path.abspath(run_dir),
    )
    return RunStore.create(run_dir, meta)


def resume_settings(store: RunStore) -> BuildSettings:
    """The stored settings of a run (InputError if its robot model has changed since). A run
    directory copied or moved since it was made writes its library into itself
    (``RUN_DIR/library.json``), never to the library file of the run it was copied from."""
    meta = store.meta()
    out = meta["out"]
    made_in = meta.get("run_dir")  # absent in stores from before it was kept
    if made_in is not None and Path(made_in) != Path(os.path.abspath(store.run_dir)):
        out = str(store.run_dir / "library.json")
    settings = BuildSettings(
        meta["robot"],
        meta["method"],
        meta["budget"],
        meta["seed"],
        out,
        # stores from before options were stored have none: the defaults
        get_method(meta["method"]).Options.from_record(meta.get("options", {})),
        world_from_record(meta["world"], f"{store.run_dir}: world") if "world" in meta else EARTH,
    )
    spec = get_robot(settings.robot)
    if meta["model_hash"] != spec.model_hash():
        raise InputError(
            f"{store.run_dir}: run was made for another {spec.name} model "
            f"({meta['model_hash']}, now {spec.model_hash()}); start a new run"
        )
    return settings


Progress = Callable[[int, float, list], None]
"""``progress(done, rate_eval_s, best_velocity_m_s_per_bin)``, called after every wait."""


def run_build(store: RunStore, executor, progress: Progress | None = None) -> BuildReport:
    """Run (or continue) the build in `store` on `executor` until its stored budget is spent.

    The method runs with the options stored with the run (`BuildSettings.options`), so a
    resumed ablation continues as the variant it started as. `BuildSession` is the usual
    caller: it starts, resumes and extends runs.
    """
    settings = resume_settings(store)
    meta = store.meta()
    spec = get_robot(settings.robot)
    optimizer = make_method(settings.method, spec, settings.options, settings.seed)
    best = BestPerBin(spec.n_bins)
    series: list[list] = []
    created_at = meta["created_at"]

    def account(outcome, finished_at: float, done: int) -> None:
        best.update(outcome)
        if done % SERIES_EVERY == 0:
            series.append([done, round(finished_at - created_at, 3), *best.velocities()])

    records = store.records()
    for n, record in enumerate(records, start=1):
        optimizer.tell(record.params, record.outcome)
        account(record.outcome, record.finished_at, n)
    done = len(records)
    stored = {r.eval_index for r in records}
    todo = _Indices(settings.budget, stored)
    if todo:
        _record_code_change(store, meta, done)

    optimizer_s = simulation_s = 0.0
    in_flight: list[int] = []
    start = time.perf_counter()

    def submit(index: int) -> None:
        nonlocal optimizer_s
        t = time.perf_counter()
        node = index % optimizer.n_nodes
        params = optimizer.ask(node, ask_rng(settings.seed, index))
        optimizer_s += time.perf_counter() - t
        executor.submit(
            Job(index, node, params, evaluation_seed(settings.seed, index), time.time())
        )

    def receive(f: Finished) -> None:
        nonlocal optimizer_s, simulation_s, done
        store.append(
            EvaluationRecord(
                f.job.index,
                f.job.node,
                f.worker,
                settings.method,
                settings.seed,
                f.outcome,
                f.job.submitted_at,
                f.started_at,
                f.finished_at,
            )
        )
        t = time.perf_counter()
        optimizer.tell(f.job.params, f.outcome)
        optimizer_s += time.perf_counter() - t
        simulation_s += f.finished_at - f.started_at
        done += 1
        account(f.outcome, f.finished_at, done)
        if done % SERIES_EVERY == 0:
            _write_series(store.run_dir / SERIES_FILE, spec.n_bins, series)
            store.set_meta("elapsed_s", meta["elapsed_s"] + time.perf_counter() - start)

    waiting_s = 0.0
    # The driver is one thread beside W busy workers: BLAS/OpenMP pools would only contend.
    # Its models only ever see finite unit-cube arrays it made itself: skip sklearn's checks.
    quick = sklearn.config_context(assume_finite=True, skip_parameter_validation=True)
    with threadpool_limits(1), quick:
        while todo and executor.n_pending < executor.n_workers:
            submit(todo.popleft())
        while executor.n_pending:
            if todo:
                in_flight.append(executor.n_pending)
            t = time.perf_counter()
            finished = executor.wait_any()
            waiting_s += time.perf_counter() - t
            for f in finished:
                receive(f)
            while todo and executor.n_pending < executor.n_workers:
                submit(todo.popleft())
            if progress is not None:
                rate = (done - len(records)) / max(time.perf_counter() - start, 1e-9)
                progress(done, rate, best.velocities())
    wall = time.perf_counter() - start
    # Everything the driver did while not blocked on the workers and not asking/telling.
    scheduling_s = max(wall - waiting_s - optimizer_s, 0.0)
    elapsed_total = meta["elapsed_s"] + wall
    store.set_meta("elapsed_s", elapsed_total)
    _write_series(store.run_dir / SERIES_FILE, spec.n_bins, series)

    library = GaitLibrary.for_robot(
        spec,
        best.gaits(),
        Provenance(
            method=settings.method,
            seed=settings.seed,
            budget=settings.budget,
            evaluations_used=done,
            wall_time_s=round(elapsed_total, 3),
            gaitplan_version=gaitplan.__version__,
            source_hash=source_hash(),
        ),
        world=settings.world.record(),
    )
    out = Path(settings.out)
    library.save(out)
    return BuildReport(
        library=library,
        out=out,
        run_dir=store.run_dir,
        n_workers=executor.n_workers,
        n_replayed=len(records),
        n_evaluated=done - len(records),
        wall_time_s=wall,
        optimizer_time_s=optimizer_s,
        scheduling_time_s=scheduling_s,
        simulation_time_s=simulation_s,
        in_flight_at_wait=in_flight,
    )


def _record_code_change(store: RunStore, meta: dict, done: int) -> None:
    """Note in the store (and warn) when this session's code differs from the code before it.

    meta["code_changes"] lists {"code_hash", "from_evaluation"} for every session that went on
    with other code than the one before it; stores older than this record have no code_hash.
    """
    changes = meta.get("code_changes", [])
    previous = changes[-1]["code_hash"] if changes else meta.get("code_hash")
    now = source_hash()
    if previous == now:
        return
    store.set_meta("code_changes", [*changes, {"code_hash": now, "from_evaluation": done}])
    warnings.warn(
        f"{store.run_dir}: continuing from evaluation {done} with other gaitplan code than "
        f"made the stored evaluations ({previous or 'unrecorded'}, now {now}); "
        "the store's meta code_changes records it",
        GaitplanWarning,
        stacklevel=2,
    )


def _write_series(path: Path, n_bins: int, rows: list[list]) -> None:
    """Rewrite the best-per-bin CSV (evaluations, elapsed_s, bin_0 … bin_{N-1}) atomically."""
    buffer = io.StringIO()
    writer = csv.writer(buffer)
    writer.writerow(["evaluations", "elapsed_s", *(f"bin_{k}" for k in range(n_bins))])
    for row in rows:
        writer.writerow(
            ["" if v is None else (f"{v:.4f}" if isinstance(v, float) else v) for v in row]
        )
    write_atomic(path, buffer.getvalue())
