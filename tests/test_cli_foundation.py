from __future__ import annotations

import json

import pytest
from click.testing import CliRunner

from gaitplan.cli import main


def snake7_spec():
    from gaitplan.robots import get_robot

    return get_robot("snake7")


def run(*args):
    return CliRunner().invoke(main, list(args))


def test_robots_lists_snake_with_everything():
    result = run("robots", "--json")
    assert result.exit_code == 0
    specs = {s["name"]: s for s in json.loads(result.output)}
    snake = specs["snake7"]
    names = [p["name"] for p in snake["params"]]
    assert names[:5] == ["nu", "dphi", "A_L", "A_R", "alpha"] and len(names) == 9
    assert snake["n_bins"] == 15 and len(snake["yaw_rate_bin_edges_deg_s"]) == 16
    assert snake["actuators"] == [f"j{i}" for i in range(1, 7)]
    assert "min_forward_velocity_m_s" in snake["stability"]
    assert run("robots").exit_code == 0


@pytest.mark.slow
def test_evaluate_json_keys_and_determinism():
    a = run("evaluate", "--robot", "snake7", "--params", "A_L=0.3", "--seed", "5", "--json")
    b = run("evaluate", "--robot", "snake7", "--params", "A_L=0.3", "--seed", "5", "--json")
    assert a.exit_code == 0, a.output
    assert a.output == b.output
    d = json.loads(a.output)
    for key in (
        "forward_velocity_m_s",
        "yaw_rate_deg_s",
        "stable",
        "bin",
        "diverged",
        "transition",
    ):
        assert key in d
    assert set(d["transition"]) >= {"dx_m", "dy_m", "dtheta_rad", "duration_s", "cov"}
    assert d["robot"] == "snake7" and d["seed"] == 5  # what was evaluated: every parameter
    assert list(d["params"]) == [p.name for p in snake7_spec().params] and d["params"]["A_L"] == 0.3
    assert len(d["transition"]["cov"]) == 3


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["--robot", "nosuch"], "unknown robot 'nosuch'"),
        (["--params", "speed=1"], "unknown parameter 'speed'"),
        (["--params", "nu=9"], "nu = 9 is outside its bounds"),
        (["--params", "nu=fast"], "nu must be a finite number"),
        (["--params", "nu=nan"], "nu must be a finite number"),
        (["--params", "nu"], "expected name=value"),
    ],
)
def test_bad_input_is_one_line_exit_1(args, fragment):
    result = CliRunner().invoke(main, ["evaluate", *args])
    assert result.exit_code == 1
    message = result.output.strip()
    assert fragment in message
    assert len(message.splitlines()) == 1 and "Traceback" not in message
