from __future__ import annotations

import json

import pytest
from click.testing import CliRunner

from gaitplan.cli import main


def run(*args):
    return CliRunner().invoke(main, list(args))


def test_robots_lists_superball_with_params_bins_and_thresholds():
    result = run("robots", "--json")
    assert result.exit_code == 0
    ball = {s["name"]: s for s in json.loads(result.output)}["superball"]
    assert [p["name"] for p in ball["params"]] == ["nu", "dphi", "A_L", "A_C", "A_R"]
    assert ball["yaw_rate_bin_edges_deg_s"] == [-10, -5, -3, -1.5, -0.5, 0.5, 1.5, 3, 5, 10]
    assert ball["n_bins"] == 9
    assert ball["stability"]["max_yaw_rate_deviation_deg_s"] == 5.0
    assert ball["stability"]["min_forward_velocity_m_s"] == 0.1
    assert len(ball["actuators"]) == 12
    text = run("robots").output
    assert "superball" in text and "A_C" in text


@pytest.mark.slow
def test_evaluate_json_has_the_same_keys_as_snake7():
    ball = run("evaluate", "--robot", "superball", "--params", "A_L=0.1", "--seed", "2", "--json")
    snake = run("evaluate", "--robot", "snake7", "--json")
    assert ball.exit_code == 0, ball.output
    b, s = json.loads(ball.output), json.loads(snake.output)
    assert set(b) == set(s) and set(b["transition"]) == set(s["transition"])
    again = run("evaluate", "--robot", "superball", "--params", "A_L=0.1", "--seed", "2", "--json")
    assert again.output == ball.output


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["evaluate", "--robot", "superball", "--params", "A_C=0.3"], "A_C = 0.3 is outside"),
        (
            ["evaluate", "--robot", "superball", "--params", "alpha=0.1"],
            "unknown parameter 'alpha'",
        ),
        (
            ["sample", "--robot", "superball", "-n", "0", "--out", "x"],
            "-n must be an integer in [1, 10000000], got 0",
        ),
        (["sample", "--robot", "nosuch", "-n", "5", "--out", "x"], "unknown robot 'nosuch'"),
    ],
)
def test_bad_input_is_one_line_exit_1(args, fragment, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = CliRunner().invoke(main, args)
    assert result.exit_code == 1
    message = result.output.strip()
    assert fragment in message
    assert len(message.splitlines()) == 1 and "Traceback" not in message
