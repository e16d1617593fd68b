"""The Ray executor against a real local Ray instance (started here, shut down after)."""

from __future__ import annotations

import shutil
import sqlite3
import tempfile

import pytest

from gaitplan.learn import BuildSettings, EvaluatorFactory, RayExecutor, run_build, start_run
from gaitplan.library import load_library

ray = pytest.importorskip(
    "ray", reason="the Ray executor needs gaitplan[ray] (.ci/run installs it)"
)
# pytest-xdist (--dist loadgroup): every Ray test on one worker, so two private Ray instances
# never start at once on a small machine
pytestmark = pytest.mark.xdist_group("ray")


@pytest.mark.slow
def test_ray_executor_builds_a_library(tmp_path, snake7, monkeypatch):
    monkeypatch.setenv("RAY_USAGE_STATS_ENABLED", "0")
    # Ray's socket paths must stay short, so its session lives in a short temp folder.
    ray_tmp = tempfile.mkdtemp(prefix="ray", dir="/tmp")
    try:
        pool = RayExecutor(EvaluatorFactory("snake7"), workers=2, _temp_dir=ray_tmp, num_cpus=2)
        settings = BuildSettings("snake7", "boknn", 16, 1, str(tmp_path / "lib.json"))
        store = start_run(settings, tmp_path / "run")
        try:
            report = run_build(store, pool)
        finally:
            pool.close()
            store.close()
    finally:
        shutil.rmtree(ray_tmp, ignore_errors=True)
    assert not ray.is_initialized()
    library = load_library(tmp_path / "lib.json", snake7)
    assert library.provenance.evaluations_used == 16
    assert set(report.in_flight_at_wait) == {2}
    with sqlite3.connect(tmp_path / "run" / "run.sqlite") as db:
        workers = {w for (w,) in db.execute("SELECT worker FROM evaluations")}
        indices = sorted(i for (i,) in db.execute("SELECT eval_index FROM evaluations"))
    assert indices == list(range(16))
    assert len(workers) == 2 and all(w.startswith("ray:") for w in workers)
