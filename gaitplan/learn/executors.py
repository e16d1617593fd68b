"""Executors: run evaluation jobs on W workers and hand back whichever finish first.

An executor is a `gaitplan.workers` pool whose workers each build their evaluator once and then
evaluate one job at a time; `wait_any` blocks until at least one job has finished, so the loop
can ask the next node the moment a worker frees.
"""

from __future__ import annotations

from gaitplan.evaluate.jobs import EvaluatorFactory, Finished, Job, run_job
from gaitplan.workers import LocalPool, RayPool, WorkerPool, make_pool

__all__ = [
    "EvaluatorFactory",
    "Executor",
    "Finished",
    "Job",
    "LocalExecutor",
    "RayExecutor",
    "make_executor",
    "run_job",
]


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
