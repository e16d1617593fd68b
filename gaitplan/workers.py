"""One worker-pool abstraction for every stage: run picklable calls on W workers, hand back
whichever finish first.

A pool's workers each build their state once (`setup()`: an evaluator, say) and then run one
call at a time as ``fn(state, *args)``. `submit` queues a call and returns its task id;
`wait_any(timeout_s)` blocks until at least one call has finished (or the timeout passed: then it
returns nothing) and returns a `TaskResult` per finished call. A call's exception travels in its
result (`TaskResult.error`, raised by `TaskResult.value()`), so the caller decides what a failure
means. A worker that dies (killed, out of memory) is replaced and the calls it was running are
queued again, at most `max_retries` times each; after that the call's result carries
`WorkerLost`; `n_retried` counts those re-queued calls, for the caller to record. `cancel` forgets a call, stopping its worker if it runs: with `wait_any`'s timeout
that is all a caller needs for a per-call time limit. Backends: `LocalPool` (spawned processes on this machine) and `RayPool` (Ray
actors, on a cluster or a private local instance). `check_executor` refuses a bad executor choice
before any work; `ray_session` holds one Ray connection for every pool a job makes (a comparison's
concurrent builds share it).
"""

from __future__ import annotations

import ctypes
import multiprocessing
import os
import signal
import socket
import sys
import time
from collections import deque
from collections.abc import Callable, Iterator
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any

from gaitplan.errors import GaitplanError, InputError
from gaitplan.files import short

__all__ = [
    "LocalPool",
    "RayPool",
    "TaskResult",
    "WorkerLost",
    "WorkerPool",
    "check_executor",
    "make_pool",
    "ray_session",
    "worker_name",
]

MAX_RETRIES = 2  # a call whose worker died is queued again this many times, then WorkerLost
LOCAL_WORKER_NICENESS = 10  # over the driver's: the driver preempts its workers


class WorkerLost(GaitplanError, RuntimeError):
    """The worker running a call died more often than the pool retries a call (one line on the
    command line, exit 1: what finished is kept, a build's run store resumes)."""


@dataclass(frozen=True)
class TaskResult:
    """A finished call: its task id, its return value or exception, and how often it was tried."""

    task_id: int
    result: Any
    error: BaseException | None
    attempts: int

    def value(self) -> Any:
        """The call's return value; re-raises its exception."""
        if self.error is not None:
            raise self.error
        return self.result


@dataclass
class _Task:
    task_id: int
    fn: Callable
    args: tuple
    attempts: int = 0


# ---------------------------------------------------------------- inside a worker

_worker_state: Any = None
_worker_name = ""


def worker_name() -> str:
    """Name of the worker this runs in (``host:pid``, ``ray:i@host:pid``); '' in the driver."""
    return _worker_name


def _die_with_parent() -> None:
    """Linux: have the kernel SIGTERM this worker when the driver dies (even by kill -9)."""
    if sys.platform.startswith("linux"):
        try:
            ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
        except OSError:
            pass


def _init_worker(setup: Callable[[], Any] | None, name: str) -> None:
    global _worker_state, _worker_name
    from threadpoolctl import threadpool_limits

    threadpool_limits(1)  # the workers own the cores; no BLAS/OpenMP threads on top
    _worker_name = name
    _worker_state = setup() if setup is not None else None


def _init_local_worker(setup: Callable[[], Any] | None) -> None:
    _die_with_parent()
    # The driver is on the critical path (an idle worker waits for its next ask) and shares
    # the cores with the workers: let it preempt them.
    os.nice(LOCAL_WORKER_NICENESS)
    _init_worker(setup, f"{socket.gethostname()}:{os.getpid()}")


def _call_in_worker(fn: Callable, args: tuple) -> Any:
    return fn(_worker_state, *args)


# ---------------------------------------------------------------- the driver's side


class WorkerPool:
    """Common interface and bookkeeping; backends implement `_start`, `_wait`, `_stop` and
    `_shutdown`."""

    def __init__(self, workers: int, max_retries: int = MAX_RETRIES):
        if workers < 1:
            raise InputError(f"workers must be >= 1, got {workers}", parameter="workers")
        self.n_workers = workers
        self.max_retries = max_retries
        self._next_id = 0
        self.n_retried = 0  # calls re-queued because their worker died
        self._queued: deque[_Task] = deque()  # submitted, not handed to a worker yet
        self._running: dict[Any, _Task] = {}  # backend handle -> task

    @property
    def n_pending(self) -> int:
        """Calls submitted and not yet returned by `wait_any`."""
        return len(self._queued) + len(self._running)

    def submit(self, fn: Callable, *args) -> int:
        """Queue ``fn(state, *args)`` (fn and args picklable); returns the task id."""
        task = _Task(self._next_id, fn, args)
        self._next_id += 1
        self._queued.append(task)
        self._dispatch()
        return task.task_id

    def wait_any(self, timeout_s: float | None = None) -> list[TaskResult]:
        """Results of the calls that finished, at least one unless `timeout_s` passed first."""
        deadline = None if timeout_s is None else time.monotonic() + timeout_s
        while self._running:
            left = None if deadline is None else max(deadline - time.monotonic(), 0.0)
            finished, lost = self._wait(left)
            results = [self._finish(h, r, e) for h, r, e in finished]
            for handle in lost:
                task = self._running.pop(handle)
                if task.attempts > self.max_retries:
                    error = WorkerLost(
                        f"worker died {task.attempts} times running task {task.task_id}"
                    )
                    results.append(TaskResult(task.task_id, None, error, task.attempts))
                else:
                    self.n_retried += 1
                    self._queued.appendleft(task)
            self._dispatch()
            if results or (deadline is not None and time.monotonic() >= deadline):
                return results
        return []

    def cancel(self, task_id: int) -> None:
        """Forget a call: dropped if still queued, its worker stopped and replaced if it runs
        (the local backend restarts every worker and queues their other calls again, uncharged)."""
        for task in self._queued:
            if task.task_id == task_id:
                self._queued.remove(task)
                return
        for handle, task in list(self._running.items()):
            if task.task_id == task_id:
                del self._running[handle]
                self._stop(handle)
                self._dispatch()
                return

    def _finish(self, handle, result, error) -> TaskResult:
        task = self._running.pop(handle)
        return TaskResult(task.task_id, result, error, task.attempts)

    def _dispatch(self) -> None:
        # At most one call per worker in flight: a backend's own queue would hide which calls
        # a dead worker was running.
        while self._queued and len(self._running) < self.n_workers:
            task = self._queued.popleft()
            task.attempts += 1
            self._running[self._start(task)] = task

    def close(self) -> None:
        """Drop the queued calls, stop the workers."""
        self._queued.clear()
        self._shutdown()
        self._running.clear()

    def __enter__(self) -> WorkerPool:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # backends
    def _start(self, task: _Task):
        raise NotImplementedError

    def _wait(self, timeout_s: float | None) -> tuple[list[tuple], list]:
        """(finished (handle, result, error) triples, handles whose worker died)."""
        raise NotImplementedError

    def _stop(self, handle) -> None:
        """Stop the worker running `handle` (no longer in `_running`) and replace it."""
        raise NotImplementedError

    def _shutdown(self) -> None:
        raise NotImplementedError


class LocalPool(WorkerPool):
    """`workers` processes on this machine, spawned (no inherited threads or locks)."""

    def __init__(
        self,
        workers: int,
        setup: Callable[[], Any] | None = None,
        max_retries: int = MAX_RETRIES,
    ):
        super().__init__(workers, max_retries)
        self._setup = setup
        self._pool = self._new_pool()

    def _new_pool(self) -> ProcessPoolExecutor:
        return ProcessPoolExecutor(
            max_workers=self.n_workers,
            mp_context=multiprocessing.get_context("spawn"),
            initializer=_init_local_worker,
            initargs=(self._setup,),
        )

    def _start(self, task: _Task) -> Future:
        return self._pool.submit(_call_in_worker, task.fn, task.args)

    def _wait(self, timeout_s):
        done, _ = wait(list(self._running), timeout=timeout_s, return_when=FIRST_COMPLETED)
        finished, lost = [], []
        for future in done:
            error = future.exception()
            if isinstance(error, BrokenProcessPool):
                lost.append(future)
            else:
                finished.append((future, None if error else future.result(), error))
        if lost:
            # A broken pool fails every call it held: replace it; the caller's loop requeues.
            lost += [f for f in self._running if f not in done]
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = self._new_pool()
        return finished, lost

    def _stop(self, handle) -> None:
        # A process pool cannot stop one call: stop every worker, requeue the others' calls.
        for process in list(getattr(self._pool, "_processes", {}).values()):
            process.terminate()
        self._pool.shutdown(wait=True, cancel_futures=True)
        self._pool = self._new_pool()
        for future in list(self._running):
            task = self._running.pop(future)
            task.attempts -= 1  # not this call's fault
            self._queued.appendleft(task)

    def _shutdown(self) -> None:
        self._pool.shutdown(wait=True, cancel_futures=True)


class _RayWorker:
    """Body of a Ray actor: the worker's state, built once."""

    def __init__(self, setup, index: int):
        _init_worker(setup, f"ray:{index}@{socket.gethostname()}:{os.getpid()}")

    def run(self, fn, args):
        return _call_in_worker(fn, args)


class RayPool(WorkerPool):
    """`workers` Ray actors, on a cluster at `address` or a private local instance.

    `address=None` starts a local Ray (``ray.init(address="local")``) and shuts it down on
    `close`; otherwise it connects to a running head (``"auto"``, ``"HOST:PORT"``, ``"ray://…"``).
    `init_kwargs` go to ``ray.init`` (e.g. ``_temp_dir``, ``num_cpus``); `workers=None` means
    one per CPU of the cluster.
    """

    def __init__(
        self,
        workers: int | None,
        setup: Callable[[], Any] | None = None,
        address: str | None = None,
        max_retries: int = MAX_RETRIES,
        **init_kwargs,
    ):
        ray = _import_ray()
        self._owns_ray = _connect_ray(address, init_kwargs)
        workers = workers if workers is not None else ray_cpus()
        try:
            super().__init__(workers, max_retries)
        except InputError:
            self._shutdown_ray()
            raise
        self._ray = ray
        self._setup = setup
        self._actor_class = ray.remote(num_cpus=1)(_RayWorker)
        self._actors = [self._actor_class.remote(setup, i) for i in range(workers)]
        self._idle = list(range(workers))
        self._actor_of: dict = {}  # object ref -> actor index

    def _start(self, task: _Task):
        i = self._idle.pop(0)
        ref = self._actors[i].run.remote(task.fn, task.args)
        self._actor_of[ref] = i
        return ref

    def _wait(self, timeout_s):
        from ray.exceptions import RayActorError, RayTaskError

        done, _ = self._ray.wait(list(self._running), num_returns=1, timeout=timeout_s)
        finished, lost = [], []
        for ref in done:
            i = self._actor_of.pop(ref)
            try:
                finished.append((ref, self._ray.get(ref), None))
            except RayActorError:
                self._actors[i] = self._actor_class.remote(self._setup, i)
                lost.append(ref)
            except RayTaskError as exc:
                finished.append((ref, None, exc.as_instanceof_cause()))
            self._idle.append(i)
        return finished, lost

    def _stop(self, handle) -> None:
        i = self._actor_of.pop(handle)
        self._ray.kill(self._actors[i])
        self._actors[i] = self._actor_class.remote(self._setup, i)
        self._idle.append(i)

    def _shutdown(self) -> None:
        for a in self._actors:
            self._ray.kill(a)
        self._shutdown_ray()

    def _shutdown_ray(self) -> None:
        if self._owns_ray:
            _import_ray().shutdown()
            self._owns_ray = False


def _import_ray():
    # gaitplan starts or joins Ray explicitly; a Ray call after shutdown (a compare thread after
    # Ctrl-C) must fail, not start a fresh local Ray (read by Ray when it is first imported)
    os.environ.setdefault("RAY_ENABLE_AUTO_CONNECT", "0")
    try:
        import ray
    except ImportError:
        raise InputError(
            "executor ray needs Ray: pip install 'gaitplan[ray]'", parameter="executor"
        ) from None
    return ray


def _connect_ray(address: str | None, init_kwargs: dict) -> bool:
    """Connect to (or, without `address`, start) Ray unless connected; True if this started it."""
    ray = _import_ray()
    if ray.is_initialized():
        return False
    if address is not None:
        _check_reachable(address)
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    init_kwargs.setdefault("include_dashboard", False)
    init_kwargs.setdefault("log_to_driver", False)
    try:
        ray.init(address=address or "local", **init_kwargs)
    except (ConnectionError, RuntimeError, ValueError) as exc:
        text = str(exc).strip()
        first_line = text.splitlines()[0] if text else type(exc).__name__
        raise InputError(
            f"address {address}: cannot start/connect Ray ({first_line})", parameter="address"
        ) from None
    return True


def check_executor(kind: str, address: str | None = None) -> None:
    """InputError, before any work, for an unknown executor, `address` without ``ray``, Ray
    not installed, or a HOST:PORT address nobody listens on."""
    if kind not in ("local", "ray"):
        raise InputError(
            f"executor {kind!r} is unknown; expected local or ray", parameter="executor"
        )
    if kind == "local":
        if address is not None:
            raise InputError("address only applies to the ray executor", parameter="address")
        return
    if address is not None:
        _check_address_form(address)
    ray = _import_ray()
    if address is not None and not ray.is_initialized():
        _check_reachable(address)


def _check_address_form(address: object) -> None:
    """``auto``, HOST:PORT or ray://HOST:PORT (PORT in 1..65535); InputError otherwise (an
    empty address would quietly start a private Ray)."""
    text = address if isinstance(address, str) else ""
    host, sep, port = text.removeprefix("ray://").rpartition(":")
    if text == "auto" or (sep and host and port.isdigit() and 1 <= int(port) <= 65535):
        return
    raise InputError(
        f"address must be auto, HOST:PORT or ray://HOST:PORT (PORT 1 to 65535), "
        f"got {short(address)}",
        parameter="address",
    )


@contextmanager
def ray_session(kind: str, address: str | None = None, **init_kwargs) -> Iterator[None]:
    """For ``ray``: one Ray connection (started or joined here, shut down after if started here)
    that every pool made inside shares; for ``local``: nothing."""
    check_executor(kind, address)
    owned = kind == "ray" and _connect_ray(address, init_kwargs)
    try:
        yield
    finally:
        if owned:
            _import_ray().shutdown()


def ray_cpus() -> int:
    """CPUs of the connected Ray cluster (every node's)."""
    return max(int(_import_ray().cluster_resources().get("CPU", 1)), 1)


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
            f"address {address}: no Ray head reachable ({exc.strerror or exc})",
            parameter="address",
        ) from None


def make_pool(
    kind: str,
    workers: int | None = None,
    setup: Callable[[], Any] | None = None,
    address: str | None = None,
    **ray_kwargs,
) -> WorkerPool:
    """`local` (process pool; default W = number of cores) or `ray` (default W = the cluster's
    CPUs)."""
    check_executor(kind, address)
    if kind == "local":
        return LocalPool(workers if workers is not None else (os.cpu_count() or 1), setup)
    return RayPool(workers, setup, address, **ray_kwargs)


def run_each(
    kind: str,
    calls: list[tuple[Callable, tuple]],
    workers: int | None = None,
    setup: Callable[[], Any] | None = None,
    address: str | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> list[Any]:
    """Run every ``(fn, args)`` of `calls` on a `make_pool` pool of at most `workers` workers
    (None: the executor's default; never more than there are calls), each worker set up by
    `setup`. The results in the order they finished; `progress(done, len(calls))` after each."""
    results: list[Any] = []
    if not calls:
        return results
    size = None if workers is None else min(workers, len(calls))
    with make_pool(kind, size, setup, address) as pool:
        for fn, args in calls:
            pool.submit(fn, *args)
        while pool.n_pending:
            for result in pool.wait_any():
                results.append(result.value())
                if progress is not None:
                    progress(len(results), len(calls))
    return results
