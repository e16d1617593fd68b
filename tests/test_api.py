"""The public API: what help(gaitplan) shows, typed errors with the CLI's messages, results as
NumPy/pandas, and a scenario made in code."""

from __future__ import annotations

import math
import pydoc
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

import gaitplan
from gaitplan.cli import main

ROOT = Path(__file__).resolve().parents[1]
FUNCTIONS = [
    "benchmark", "build_library", "compare_methods", "evaluate_gait", "evaluate_gaits", "library_frame",
    "load_library", "load_robot", "load_scenario", "load_world", "make_scenario", "sample",
    "solve", "write_recording",
]  # fmt: skip


def test_help_lists_every_public_function_with_a_docstring():
    text = pydoc.render_doc(gaitplan, renderer=pydoc.plaintext)
    for name in FUNCTIONS:
        assert f"\n    {name}(" in text, name
        assert getattr(gaitplan, name).__doc__, name
    for name in gaitplan.__all__:
        assert getattr(gaitplan, name) is not None
    with pytest.raises(AttributeError):
        gaitplan.not_a_name  # noqa: B018


@pytest.mark.parametrize(
    "call, cli, message",
    [
        (lambda: gaitplan.solve(ROOT / "scenarios/goal8.yaml", time_limit_s=math.nan),
         ["solve", str(ROOT / "scenarios/goal8.yaml"), "--time-limit", "nan"],
         "must be a finite number in (0, 604800], got nan"),
        (lambda: gaitplan.solve(ROOT / "scenarios/goal8.yaml", planner=""),
         ["solve", str(ROOT / "scenarios/goal8.yaml"), "--planner", ""],
         "unknown planner ''"),
        (lambda: gaitplan.build_library("snake7", "mc", 0),
         ["build-library", "--method", "mc", "--budget", "0"],
         "must be an integer in [1, 10000000], got 0"),
        (lambda: gaitplan.evaluate_gait("snake7", {"nu": 99.0}),
         ["evaluate", "--params", "nu=99"],
         "nu = 99 is outside its bounds"),
        (lambda: gaitplan.compare_methods("snake7", "", 1, 25, "unused"),
         ["compare", "--methods", "", "--budget", "25", "--out", "unused"],
         "must be a non-empty comma list"),
    ],
)  # fmt: skip
def test_bad_arguments_raise_typed_errors_with_the_cli_message(call, cli, message):
    with pytest.raises(gaitplan.InputError) as exc:
        call()
    assert message in str(exc.value) and "\n" not in str(exc.value)
    result = CliRunner().invoke(main, cli)
    assert result.exit_code == 1 and message in result.stderr


@pytest.mark.slow
def test_evaluate_batch_checks_shapes_and_matches_single_evaluations():
    robot = gaitplan.load_robot("snake7")
    with pytest.raises(gaitplan.InputError, match=r"params must have shape \(n, 9\)"):
        gaitplan.evaluate_gaits(robot, np.zeros((2, 3)), [0, 0])
    default = np.asarray(robot.default_params)
    [batch] = gaitplan.evaluate_gaits(robot, default[None, :], [0])
    single = gaitplan.evaluate_gait(robot, seed=0)
    assert batch.forward_velocity_m_s == single.forward_velocity_m_s > 0.3


def test_library_frame_has_one_row_per_gait_in_si_units():
    frame = gaitplan.library_frame(ROOT / "libraries" / "snake7_boknn.json")
    lib = gaitplan.load_library(ROOT / "libraries" / "snake7_boknn.json")
    assert len(frame) == len(lib.gaits)
    assert {"bin", "forward_velocity_m_s", "yaw_rate_deg_s", "dx_m", *lib.param_names} <= set(frame)
    assert (frame["yaw_low_deg_s"] <= frame["yaw_rate_deg_s"]).all()
    assert (frame["yaw_rate_deg_s"] < frame["yaw_high_deg_s"]).all()


def test_a_scenario_made_in_code_is_validated_like_a_file():
    scenario = gaitplan.make_scenario(
        name="free-east", robot="snake7", start=(0, 0, 0), goal=(2.0, 0.0, 0.3),
        bounds=(-3, 3, -3, 3), library=ROOT / "libraries" / "snake7_boknn.json",
    )  # fmt: skip
    assert scenario.goal.radius_m == 0.3 and scenario.obstacles == ()
    with pytest.raises(gaitplan.ScenarioError, match="goal.radius must be > 0"):
        gaitplan.make_scenario(
            name="bad", robot="snake7", start=(0, 0, 0), goal=(2, 0, -1), bounds=(-3, 3, -3, 3)
        )


@pytest.mark.slow
def test_solve_returns_the_plan_tree_and_executed_trajectory():
    solution = gaitplan.solve(ROOT / "scenarios" / "free" / "goal1.yaml")
    executed = solution.result.executed
    assert executed.reached_goal and not executed.collided
    assert executed.trajectory.shape == (len(executed.time_s), 3)
    assert len(solution.tree.nodes) >= len(solution.result.plan) + 1


@pytest.mark.slow
def test_the_readme_api_reference_is_current():
    import subprocess
    import sys

    proc = subprocess.run(
        [sys.executable, str(ROOT / "tools" / "api_reference.py"), "--check"],
        capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stdout
