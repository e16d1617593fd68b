from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import pytest

os.environ.setdefault("MUJOCO_GL", "egl")
# Ray reads this when first imported (the Ray tests import it before gaitplan does): after a
# test's Ray is shut down (Ctrl-C), a thread still calling Ray fails instead of starting another
os.environ.setdefault("RAY_ENABLE_AUTO_CONNECT", "0")


def pytest_collection_modifyitems(config, items):
    """On a pytest-xdist worker, the slow tests first (otherwise in file order): `--dist
    loadgroup` hands out the xdist groups, then single tests in this order, so the long ones
    start early and the run ends on short ones instead of one worker finishing a long test
    alone. Every worker sorts the same way (xdist requires one collection order)."""
    if hasattr(config, "workerinput"):
        items.sort(key=lambda item: item.get_closest_marker("slow") is None)


def pytest_keyboard_interrupt(excinfo):
    """Ctrl-C: library threads and atexit handlers that log after pytest closed its capture
    streams stay silent instead of printing "--- Logging error ---" tracebacks."""
    import logging

    logging.raiseExceptions = False


@pytest.fixture(scope="session")
def snake7():
    from gaitplan.robots import get_robot

    return get_robot("snake7")


@pytest.fixture(scope="session")
def snake_evaluator(snake7):
    from gaitplan.evaluate import Evaluator

    return Evaluator(snake7, n_threads=2)


@pytest.fixture(scope="session")
def superball():
    from gaitplan.robots import get_robot

    return get_robot("superball")


@pytest.fixture(scope="session")
def superball_evaluator(superball):
    from gaitplan.evaluate import Evaluator

    return Evaluator(superball, n_threads=2)


def stored_evaluations(run_dir) -> list[tuple]:
    """What a build's run store evaluated, in ask order (not which worker or when)."""
    import sqlite3

    columns = (
        "eval_index, node, eval_seed, params, forward_velocity_m_s, yaw_rate_deg_s, stable, bin"
    )
    with sqlite3.connect(f"{run_dir}/run.sqlite") as db:
        return list(db.execute(f"SELECT {columns} FROM evaluations ORDER BY eval_index"))


@dataclass(frozen=True)
class QDCompare:
    """A `gaitplan compare` run: its output folder, the CLI arguments that made it, its
    methods and budget (evaluations per pair)."""

    out: Path
    args: list[str]
    methods: tuple[str, ...]
    budget: int


@pytest.fixture(scope="session")
def qd_compare(tmp_path_factory) -> QDCompare:
    """`gaitplan compare` of cma-mae, bop-elites and gp-elites on snake7, one trial of 25
    evaluations each (the smallest compare budget) on 2 workers: one per pair at a time, so
    each pair's evaluations are what any single-worker run of its seed evaluates. Its tests
    (tests/test_compare.py: the compare itself and interrupted runs resumed into its pairs;
    tests/test_ray_jobs.py: the same compare on Ray) are in xdist group "ray", so that
    `--dist loadgroup` runs it once."""
    from click.testing import CliRunner

    from gaitplan.cli import main

    methods, budget = ("cma-mae", "bop-elites", "gp-elites"), 25
    out = tmp_path_factory.mktemp("qd") / "qd"
    args = ["compare", "--robot", "snake7", "--methods", ",".join(methods), "--trials", "1",
            "--workers", "2", "--out", str(out), "--budget", str(budget)]  # fmt: skip
    result = CliRunner().invoke(main, args)
    assert result.exit_code == 0, result.output
    return QDCompare(out, args, methods, budget)


@pytest.fixture(scope="session")
def evaluations():
    """`stored_evaluations`: a run store's evaluations in ask order."""
    return stored_evaluations
