"""What an evaluation worker runs: a `Job` in, a `Finished` out, its evaluator made once by an
`EvaluatorFactory` (`gaitplan.evaluate.evaluator`'s).

These live outside `gaitplan.learn` so that a worker process (spawned, or a Ray actor) imports
only the simulator to unpickle them, not the methods' scikit-learn and SciPy: a worker starts
in about a second instead of about four.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from gaitplan.evaluate.evaluator import EvaluatorFactory
from gaitplan.evaluate.outcome import GaitOutcome
from gaitplan.workers import worker_name

__all__ = ["EvaluatorFactory", "Finished", "Job", "run_job"]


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
