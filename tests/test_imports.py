"""No import cycle inside gaitplan (tools/check_imports.py), and the check finds one when there is."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
TOOL = ROOT / "tools" / "check_imports.py"


def check(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, str(TOOL), *args], capture_output=True, text=True, timeout=60
    )


@pytest.mark.slow
def test_gaitplan_has_no_import_cycle():
    proc = check()
    assert proc.stderr == ""
    assert proc.returncode == 0 and proc.stdout.startswith("no import cycle in "), proc.stdout


def test_a_cycle_through_a_function_level_import_and_a_package_init_is_found(tmp_path):
    pkg = tmp_path / "pkg"
    (pkg / "sub").mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "sub" / "__init__.py").write_text("from pkg.sub.inner import thing\n")
    (pkg / "sub" / "inner.py").write_text("thing = 1\n")
    (pkg / "a.py").write_text("from pkg.sub import thing\n")
    (pkg / "sub" / "inner.py").write_text("def f():\n    from ..a import x\n\nthing = 1\n")
    (pkg / "free.py").write_text("import pkg.a\n")
    proc = check(str(pkg))
    assert proc.returncode == 1
    assert proc.stdout.strip() == "import cycle: pkg.a -> pkg.sub -> pkg.sub.inner -> pkg.a"


def test_siblings_importing_each_other_through_their_package_are_no_cycle(tmp_path):
    pkg = tmp_path / "pkg"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("from pkg.a import x\nfrom pkg.b import y\n")
    (pkg / "a.py").write_text("x = 1\n")
    (pkg / "b.py").write_text("from pkg.a import x\ny = x\n")
    proc = check(str(pkg))
    assert proc.returncode == 0 and "in 3 modules" in proc.stdout


def _loaded_after_unpickling(sent: bytes, modules: tuple[str, ...]) -> list[str]:
    """Which of `modules` a fresh interpreter has imported after unpickling `sent`."""
    probe = (
        "import pickle, sys; pickle.loads(sys.stdin.buffer.read()); "
        f"print(','.join(m for m in {modules!r} if m in sys.modules))"
    )
    proc = subprocess.run(
        [sys.executable, "-c", probe], input=sent, capture_output=True, timeout=60, cwd=ROOT
    )
    assert proc.returncode == 0, proc.stderr.decode()[-2000:]
    return [m for m in proc.stdout.decode().strip().split(",") if m]


@pytest.mark.slow
def test_a_benchmark_pool_worker_unpickles_its_runs_without_planning():
    """What a benchmark's pool worker receives (the isolated call, a run pickled as bytes)
    loads none of planning: only the run's own process imports MuJoCo, OMPL and Rerun."""
    import pickle

    from gaitplan.bench import make_jobs, run_planning_job
    from gaitplan.isolated import call_payload, run_isolated

    (job,) = make_jobs(["scenarios/free/goal1.yaml"], ["random-cpg"], ["astar-plain"], 1, 1.0)
    sent = pickle.dumps((run_isolated, (call_payload(run_planning_job, job, ROOT), 10.0)))
    heavy = ("gaitplan.bench", "gaitplan.plan", "mujoco", "ompl", "rerun", "numpy")
    assert _loaded_after_unpickling(sent, heavy) == []


@pytest.mark.slow
def test_an_evaluation_worker_unpickles_its_jobs_without_the_learning_methods():
    """What a build's worker receives (its evaluator's recipe, a job, the call) loads the
    simulator only: no scikit-learn, SciPy or pandas, which took seconds per worker start."""
    import pickle

    import numpy as np

    from gaitplan.learn import EvaluatorFactory, Job
    from gaitplan.learn.executors import run_job

    sent = pickle.dumps((EvaluatorFactory("snake7"), Job(0, 3, np.zeros(4), 7, 0.0), run_job))
    learning = ("gaitplan.learn", "sklearn", "scipy", "pandas")
    assert _loaded_after_unpickling(sent, learning) == []
