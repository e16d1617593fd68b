from __future__ import annotations

import os

import pytest

os.environ.setdefault("MUJOCO_GL", "egl")
# Ray reads this when first imported (the Ray tests import it before gaitplan does): after a
# test's Ray is shut down (Ctrl-C), a thread still calling Ray fails instead of starting another
os.environ.setdefault("RAY_ENABLE_AUTO_CONNECT", "0")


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
