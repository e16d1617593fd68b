"""Executors: run evaluation jobs on W workers and hand back whichever finish first.

An executor is a `gaitplan.workers` pool whose workers each build their evaluator once and then
evaluate one job at a time; `wait_any` blocks until at least one job has finished, so the loop
can ask the next node the moment a worker frees.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from gaitplan.evaluate.outcome import GaitOutcome
from gaitplan.workers import LocalPool, RayPool, WorkerPool, make_pool, worker_name


@dataclass(frozen=True)
class Job:
    """One evaluation to run: the `index`-th ask of the run, made by node `node`."""

    index: int
    node: int
    params: np.ndarray
    seed: int
    submitted_at: float


@dataclass(frozen=True)
class Finished:
    """A job's outcome, which worker ran it and when (unix time on the worker's clock)."""

    job: Job
    outcome: GaitOutcome
    worker: str
    started_at: float
    finished_at: float


def run_job(evaluator, job: Job) -> Finished:
    """Evaluate `job` with the worker's `evaluator` (the pool's call)."""
    started = time.time()
    outcome = evaluator.evaluate(job.params, seed=job.seed)
    return Finished(job, outcome, worker_name(), started, time.time())


class Executor:
    """Evaluation jobs on a worker pool whose workers hold one evaluator each."""

    def __init__(self, pool: WorkerPool):
        self.pool = pool

    @property
    def n_workers(self) -> int:
        return self.pool.n_workers

    @property
    def n_pending(self) -> int:
        return self.pool.n_pending

    def submit(self, job: Job) -> None:
        self.pool.submit(run_job, job)

    def wait_any(self) -> list[Finished]:
        """The jobs that finished (at least one); an evaluation's exception is raised here."""
        return [r.value() for r in self.pool.wait_any()]

    def close(self) -> None:
        self.pool.close()

    def __enter__(self) -> Executor:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


class LocalExecutor(Executor):
    """A pool of `workers` spawned processes on this machine."""

    def __init__(self, factory, workers: int):
        super().__init__(LocalPool(workers, factory))


class RayExecutor(Executor):
    """`workers` Ray actors at `address` (None: a private local Ray); see `RayPool`."""

    def __init__(self, factory, workers: int, address: str | None = None, **init_kwargs):
        super().__init__(RayPool(workers, factory, address, **init_kwargs))


def make_executor(
    kind: str, factory, workers: int | None = None, address: str | None = None, **ray_kwargs
) -> Executor:
    """`local` (process pool, default W = number of cores) or `ray`."""
    return Executor(make_pool(kind, workers, factory, address, **ray_kwargs))
