from __future__ import annotations

import os

import pytest

os.environ.setdefault("MUJOCO_GL", "egl")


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
