"""The worker pool: every call's result once, errors in results, dead workers replaced."""

from __future__ import annotations

import os
import signal
import time
from pathlib import Path

import pytest

from gaitplan.errors import InputError
from gaitplan.workers import (
    LocalPool,
    WorkerLost,
    check_executor,
    make_pool,
    run_each,
    worker_name,
)


def offset_setup() -> int:
    return 1000


def add_offset(offset: int, x: int) -> tuple[int, str]:
    return offset + x, worker_name()


def fail(offset: int, x: int) -> int:
    raise ValueError(f"bad {x}")


def die_once(offset: int, marker: str, x: int) -> int:
    """Kill this worker the first time any call reaches here (the marker file remembers)."""
    try:
        Path(marker).touch(exist_ok=False)
    except FileExistsError:
        return offset + x
    os.kill(os.getpid(), signal.SIGKILL)
    return -1  # never reached


def always_die(offset: int) -> None:
    os.kill(os.getpid(), signal.SIGKILL)


def nap(offset: int, seconds: float) -> float:
    time.sleep(seconds)
    return seconds


def drain(pool) -> dict[int, object]:
    results = {}
    while pool.n_pending:
        for r in pool.wait_any():
            assert r.task_id not in results
            results[r.task_id] = r
    return results


@pytest.mark.slow
def test_every_call_returns_once_on_workers_built_by_setup():
    with LocalPool(2, offset_setup) as pool:
        ids = {pool.submit(add_offset, x): x for x in range(6)}
        assert pool.n_pending == 6
        results = drain(pool)
    assert {ids[i]: r.value()[0] for i, r in results.items()} == {x: 1000 + x for x in range(6)}
    names = {r.value()[1] for r in results.values()}
    assert 1 <= len(names) <= 2 and all(n.endswith(tuple("0123456789")) for n in names)
    assert worker_name() == ""  # the driver is no worker


@pytest.mark.slow
def test_a_calls_exception_travels_in_its_result():
    with LocalPool(1, offset_setup) as pool:
        bad, good = pool.submit(fail, 3), pool.submit(add_offset, 4)
        results = drain(pool)
    assert isinstance(results[bad].error, ValueError) and results[bad].attempts == 1
    with pytest.raises(ValueError, match="bad 3"):
        results[bad].value()
    assert results[good].value()[0] == 1004


@pytest.mark.slow
def test_a_killed_worker_is_replaced_and_its_call_queued_again(tmp_path):
    marker = str(tmp_path / "died")
    with LocalPool(2, offset_setup) as pool:
        ids = {pool.submit(die_once, marker, x): x for x in range(8)}
        results = drain(pool)
    assert Path(marker).exists()  # a worker really died
    assert sorted(ids[i] for i in results) == list(range(8))  # each call's result exactly once
    assert all(r.value() == 1000 + ids[i] for i, r in results.items())
    assert max(r.attempts for r in results.values()) == 2
    assert pool.n_retried >= 1  # what a caller records (compare: the store's worker_retries)


@pytest.mark.slow
def test_a_call_that_always_kills_its_worker_ends_in_worker_lost():
    with LocalPool(1, offset_setup, max_retries=1) as pool:
        doomed = pool.submit(always_die)
        fine = pool.submit(add_offset, 1)
        results = drain(pool)
    assert isinstance(results[doomed].error, WorkerLost) and results[doomed].attempts == 2
    assert results[fine].value()[0] == 1001


@pytest.mark.slow
def test_wait_any_returns_nothing_when_its_timeout_passes_first():
    with LocalPool(1, offset_setup) as pool:
        pool.submit(nap, 0.2)
        pool.wait_any()  # the worker has started (spawn + setup took longer than the nap)
        pool.submit(nap, 2.0)
        t = time.monotonic()
        assert pool.wait_any(timeout_s=0.3) == []
        assert 0.25 < time.monotonic() - t < 1.5 and pool.n_pending == 1


def test_bad_pool_arguments_name_their_parameter():
    with pytest.raises(InputError, match="workers must be >= 1, got 0") as info:
        LocalPool(0)
    assert info.value.parameter == "workers"
    with pytest.raises(InputError, match="address only applies") as info:
        make_pool("local", 1, address="localhost:6379")
    assert info.value.parameter == "address"
    with pytest.raises(InputError, match="executor 'slurm' is unknown") as info:
        check_executor("slurm")
    assert info.value.parameter == "executor"


@pytest.mark.slow
def test_a_cancelled_call_is_forgotten_and_its_worker_stopped():
    with LocalPool(2, offset_setup) as pool:
        pool.submit(nap, 0.1)
        pool.wait_any()  # workers up
        hung, quick = pool.submit(nap, 60.0), pool.submit(nap, 0.5)
        queued = pool.submit(add_offset, 7)
        pool.cancel(queued)  # not started yet: dropped
        assert pool.wait_any(timeout_s=0.2) == []
        t = time.monotonic()
        pool.cancel(hung)  # running: its worker is stopped
        results = drain(pool)
        assert time.monotonic() - t < 20  # nobody waited for the 60 s call
        assert set(results) == {quick} and results[quick].value() == 0.5
        assert results[quick].attempts == 1  # restarted with the pool, not charged
        assert pool.submit(add_offset, 1) is not None and drain(pool)  # the pool still works


@pytest.mark.slow
def test_run_each_returns_every_calls_result_once_and_counts_them():
    seen = []
    results = run_each(
        "local",
        [(add_offset, (x,)) for x in range(4)],
        workers=8,
        setup=offset_setup,
        progress=lambda done, total: seen.append((done, total)),
    )
    assert sorted(value for value, _ in results) == [1000, 1001, 1002, 1003]
    assert seen == [(1, 4), (2, 4), (3, 4), (4, 4)]
    assert run_each("local", [], workers=2) == []
