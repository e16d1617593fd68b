"""compare, sample and benchmark on a private local Ray instance (one per module): the same results
as the local executor, and a Ray worker killed mid-compare costs a retry, not an evaluation."""

from __future__ import annotations

import os
import shutil
import signal
import sqlite3
import tempfile
import threading
import time
from pathlib import Path

import pytest

from gaitplan import api

ray = pytest.importorskip(
    "ray", reason="the Ray executor needs gaitplan[ray] (.ci/run installs it)"
)
# pytest-xdist (--dist loadgroup): every Ray test on one worker, so two private Ray instances
# never start at once on a small machine (and the QD compare shared with test_compare runs once)
pytestmark = pytest.mark.xdist_group("ray")
psutil = pytest.importorskip("psutil")

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def local_ray():
    """One Ray instance for the module (start-up costs seconds); every pool made joins it."""
    os.environ["RAY_USAGE_STATS_ENABLED"] = "0"
    temp_dir = tempfile.mkdtemp(prefix="ray", dir="/tmp")  # Ray's socket paths must stay short
    ray.init(
        address="local", include_dashboard=False, _temp_dir=temp_dir, num_cpus=2,
        log_to_driver=False,
    )  # fmt: skip
    try:
        yield
    finally:
        ray.shutdown()
        shutil.rmtree(temp_dir, ignore_errors=True)


def _ray_workers() -> list:
    """This test's Ray worker processes (descendants of this driver), not anyone else's."""
    found = []
    for p in psutil.Process().children(recursive=True):
        try:
            if "_RayWorker" in " ".join(p.cmdline()):
                found.append(p)
        except psutil.Error:
            pass
    return found


def _kill_one_worker_mid_run(out: Path, stop: threading.Event, killed: list) -> None:
    """Once a pair has stored a few evaluations, SIGKILL one Ray worker process."""
    while not stop.is_set():
        stores = list((out / "runs").glob("*/run.sqlite"))
        counts = []
        for s in stores:
            try:
                with sqlite3.connect(s) as db:
                    counts.append(db.execute("SELECT COUNT(*) FROM evaluations").fetchone()[0])
            except sqlite3.Error:
                pass
        workers = _ray_workers()
        if counts and max(counts) >= 3 and workers:
            os.kill(workers[0].pid, signal.SIGKILL)
            killed.append(workers[0].pid)
            return
        time.sleep(0.2)


@pytest.mark.slow
def test_compare_on_ray_matches_local_and_survives_a_killed_worker(
    tmp_path, local_ray, qd_compare, evaluations
):
    """The QD compare (tests/conftest.py's, local) again on Ray, a Ray worker killed mid-run."""
    local, on_ray = qd_compare.out, tmp_path / "ray"
    methods, budget = list(qd_compare.methods), qd_compare.budget
    stop, killed = threading.Event(), []
    killer = threading.Thread(target=_kill_one_worker_mid_run, args=(on_ray, stop, killed))
    killer.start()
    try:
        api.compare_methods("snake7", methods, 1, budget, on_ray, workers=2, executor="ray")
    finally:
        stop.set()
        killer.join()
    assert killed, "no Ray worker was killed"
    retries = 0
    for pair in (f"{m}-t0" for m in methods):
        rows = evaluations(on_ray / "runs" / pair)
        assert [r[0] for r in rows] == list(range(budget))  # every evaluation exactly once
        assert rows == evaluations(local / "runs" / pair)  # one worker per pair: deterministic
        with sqlite3.connect(on_ray / "runs" / pair / "run.sqlite") as db:
            (value,) = db.execute("SELECT value FROM meta WHERE key='worker_retries'").fetchone()
            retries += int(value)
        with sqlite3.connect(on_ray / "runs" / pair / "run.sqlite") as db:
            workers = {w for (w,) in db.execute("SELECT worker FROM evaluations")}
        assert all(w.startswith("ray:") for w in workers)
    assert retries >= 1  # the killed worker's call was retried and recorded
    assert (on_ray / "best_per_bin.csv").read_text() == (local / "best_per_bin.csv").read_text()


@pytest.mark.slow
def test_sample_on_ray_writes_the_same_rows_as_local(tmp_path, local_ray):
    api.sample("snake7", 8, tmp_path / "local", seed=5, workers=2)
    api.sample("snake7", 8, tmp_path / "ray", seed=5, workers=2, executor="ray")
    local = (tmp_path / "local" / "samples.csv").read_text().splitlines()
    on_ray = (tmp_path / "ray" / "samples.csv").read_text().splitlines()
    assert local[0] == on_ray[0] and len(local) == 9
    assert sorted(local[1:]) == sorted(on_ray[1:])  # chunks may finish in another order


@pytest.mark.slow
def test_benchmark_on_ray_matches_local(tmp_path, local_ray):
    scenarios = [ROOT / "scenarios/free/goal1.yaml"]
    library = str(ROOT / "libraries/snake7_boknn.json")
    given = dict(runs=1, time_limit_s=20.0, workers=2)
    local = api.benchmark(scenarios, [library], ["astar"], tmp_path / "local", **given)
    on_ray = api.benchmark(
        scenarios, [library], ["astar"], tmp_path / "ray", executor="ray", **given
    )
    assert [r.ok for r in on_ray] == [True]

    def deterministic(r):
        return (r.status, r.reached_goal, r.nodes_expanded, r.physics_propagations, r.path_length_m)

    assert [deterministic(r.result) for r in on_ray] == [deterministic(r.result) for r in local]
    assert [r.attempts for r in on_ray] == [1]
