"""Executors: run evaluation jobs on W workers and hand back whichever finish first.

Each worker builds its evaluator once (process-pool initializer / Ray actor constructor) and
then evaluates one job at a time. `wait_any` blocks until at least one job has finished, so the
loop can ask the next node the moment a worker frees.
"""

from __future__ import annotations

import ctypes
import multiprocessing
import os
import signal
import socket
import sys
import time
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import dataclass

import numpy as np

from gaitplan.errors import InputError
from gaitplan.evaluate.outcome import GaitOutcome
from gaitplan.worlds import EARTH, World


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


@dataclass(frozen=True)
class EvaluatorFactory:
    """Picklable recipe for a worker's evaluator: a registered robot in a world, one thread."""

    robot: str
    world: World = EARTH

    def __call__(self):
        from gaitplan.evaluate import Evaluator
        from gaitplan.robots import get_robot

        return Evaluator(get_robot(self.robot), n_threads=1, world=self.world)


def run_job(evaluator, job: Job, worker: str) -> Finished:
    started = time.time()
    outcome = evaluator.evaluate(job.params, seed=job.seed)
    return Finished(job, outcome, worker, started, time.time())


_worker_evaluator = None


def _die_with_parent() -> None:
    """Linux: have the kernel SIGTERM this worker when the driver dies (even by kill -9)."""
    if sys.platform.startswith("linux"):
        try:
            ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
        except OSError:
            pass


def _init_worker(factory) -> None:
    global _worker_evaluator
    from threadpoolctl import threadpool_limits

    _die_with_parent()

    threadpool_limits(1)  # the workers own the cores; no BLAS/OpenMP threads on top
    _worker_evaluator = factory()


def _run_in_worker(job: Job) -> Finished:
    return run_job(_worker_evaluator, job, f"{socket.gethostname()}:{os.getpid()}")


class LocalExecutor:
    """A pool of `workers` processes on this machine (spawned, so no inherited threads)."""

    def __init__(self, factory, workers: int):
        if workers < 1:
            raise InputError(f"--workers must be >= 1, got {workers}")
        self.n_workers = workers
        self._pool = ProcessPoolExecutor(
            max_workers=workers,
            mp_context=multiprocessing.get_context("spawn"),
            initializer=_init_worker,
            initargs=(factory,),
        )
        self._pending: set[Future] = set()

    @property
    def n_pending(self) -> int:
        return len(self._pending)

    def submit(self, job: Job) -> None:
        self._pending.add(self._pool.submit(_run_in_worker, job))

    def wait_any(self) -> list[Finished]:
        done, self._pending = wait(self._pending, return_when=FIRST_COMPLETED)
        return [f.result() for f in done]

    def close(self) -> None:
        for f in self._pending:
            f.cancel()
        self._pool.shutdown(wait=True, cancel_futures=True)


class _RayWorker:
    """Body of a Ray actor: one evaluator, built once."""

    def __init__(self, factory, name: str):
        from threadpoolctl import threadpool_limits

        threadpool_limits(1)
        self.evaluator = factory()
        self.name = f"ray:{name}@{socket.gethostname()}:{os.getpid()}"

    def run(self, job: Job) -> Finished:
        return run_job(self.evaluator, job, self.name)


class RayExecutor:
    """`workers` Ray actors, on a cluster at `address` or a private local instance.

    `address=None` starts a local Ray (``ray.init(address="local")``) and shuts it down on
    `close`; otherwise it connects to a running head (``"auto"``, ``"HOST:PORT"``, ``"ray://…"``).
    """

    def __init__(self, factory, workers: int, address: str | None = None, **init_kwargs):
        try:
            import ray
        except ImportError:
            raise InputError("--executor ray needs Ray: pip install 'gaitplan[ray]'") from None
        if workers < 1:
            raise InputError(f"--workers must be >= 1, got {workers}")
        self._ray = ray
        self._owns_ray = False
        if not ray.is_initialized():
            if address is not None:
                _check_reachable(address)
            os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
            init_kwargs.setdefault("include_dashboard", False)
            init_kwargs.setdefault("log_to_driver", False)
            try:
                ray.init(address=address or "local", **init_kwargs)
            except (ConnectionError, RuntimeError, ValueError) as exc:
                first_line = (
                    str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
                )
                raise InputError(
                    f"--address {address}: cannot start/connect Ray ({first_line})"
                ) from None
            self._owns_ray = True
        actor = ray.remote(num_cpus=1)(_RayWorker)
        self.n_workers = workers
        self._actors = [actor.remote(factory, str(i)) for i in range(workers)]
        self._idle = list(range(workers))
        self._pending: dict = {}  # object ref -> actor index

    @property
    def n_pending(self) -> int:
        return len(self._pending)

    def submit(self, job: Job) -> None:
        if not self._idle:
            raise RuntimeError("every Ray worker is busy; wait_any first")
        i = self._idle.pop(0)
        self._pending[self._actors[i].run.remote(job)] = i

    def wait_any(self) -> list[Finished]:
        done, _ = self._ray.wait(list(self._pending), num_returns=1)
        results = []
        for ref in done:
            self._idle.append(self._pending.pop(ref))
            results.append(self._ray.get(ref))
        return results

    def close(self) -> None:
        for a in self._actors:
            self._ray.kill(a)
        if self._owns_ray:
            self._ray.shutdown()


def _check_reachable(address: str, timeout_s: float = 5.0) -> None:
    """Fail fast on a HOST:PORT (or ray://HOST:PORT) nobody listens on; Ray itself retries
    for minutes before giving up."""
    hostport = address.removeprefix("ray://")
    host, sep, port = hostport.rpartition(":")
    if not sep or not port.isdigit():
        return  # "auto", "local" and the like: Ray resolves those itself
    try:
        socket.create_connection((host, int(port)), timeout=timeout_s).close()
    except OSError as exc:
        raise InputError(
            f"--address {address}: no Ray head reachable ({exc.strerror or exc})"
        ) from None


def make_executor(
    kind: str, factory, workers: int | None = None, address: str | None = None, **ray_kwargs
):
    """`local` (process pool, default W = number of cores) or `ray`."""
    workers = workers if workers is not None else (os.cpu_count() or 1)
    if kind == "local":
        if address is not None:
            raise InputError("--address only applies to --executor ray")
        return LocalExecutor(factory, workers)
    if kind == "ray":
        return RayExecutor(factory, workers, address, **ray_kwargs)
    raise InputError(f"unknown executor {kind!r}; expected local or ray")
