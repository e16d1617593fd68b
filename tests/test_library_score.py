"""`gaitplan library score`: a suite solved and executed with a library, one row per scenario,
missed goals at the stated penalty; suites from folders; bad input refused before any solve."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest
from click.testing import CliRunner

from gaitplan import api
from gaitplan.bench.library_score import COLUMNS, suite_scenarios
from gaitplan.cli import main
from gaitplan.errors import InputError

ROOT = Path(__file__).resolve().parents[1]
LIBRARY = ROOT / "libraries" / "snake7_boknn.json"
FREE = ROOT / "scenarios" / "free"


def test_suite_folders_list_their_scenarios(tmp_path):
    assert suite_scenarios(ROOT / "scenarios" / "suites" / "snake7")[0].name == "goal1.yaml"
    for robot in ("snake7", "superball", "ant"):
        for path in suite_scenarios(ROOT / "scenarios" / "suites" / robot):
            assert path.is_file() and ".." not in path.parts
    assert suite_scenarios(FREE) == sorted(FREE.glob("*.yaml"))
    assert suite_scenarios([FREE / "goal2.yaml", FREE]) == [FREE / "goal2.yaml"] + [
        p for p in sorted(FREE.glob("*.yaml")) if p.name != "goal2.yaml"
    ]
    (tmp_path / "suite.yaml").write_text("scenarios: [missing.yaml]\n")
    with pytest.raises(InputError, match="scenario 'missing.yaml' is not a file"):
        suite_scenarios(tmp_path)
    (tmp_path / "suite.yaml").write_text("scenarios: []\n")
    with pytest.raises(InputError, match="non-empty list"):
        suite_scenarios(tmp_path)
    with pytest.raises(InputError, match="no such scenario file or suite folder"):
        suite_scenarios(tmp_path / "nowhere")
    (tmp_path / "empty").mkdir()
    with pytest.raises(InputError, match="holds no scenario"):
        suite_scenarios(tmp_path / "empty")


@pytest.mark.slow
def test_a_reached_goal_scores_its_executed_time_and_a_miss_the_penalty(tmp_path):
    score = api.score_library(LIBRARY, [FREE / "goal1.yaml"], tmp_path / "out")
    [s] = score.scores
    assert s.status == "solved" and s.reached == s.draws == 1 and s.collided == 0
    assert 0 < s.time_to_goal_s <= s.planned_s + 1e-9  # open loop: reached within the plan
    assert s.score_s == s.time_to_goal_s == score.mean_score_s
    assert s.nodes_expanded > 0 and s.physics_propagations > 0 and s.wall_time_s > 0
    assert s.penalty_s == 2 * s.time_limit_s == 600.0  # the scenario's 300 s limit
    rows = list(csv.DictReader((tmp_path / "out" / "score.csv").open()))
    assert tuple(rows[0]) == COLUMNS and float(rows[0]["score_s"]) == s.score_s
    assert "1 of 1 goals reached" in (tmp_path / "out" / "score.md").read_text()

    # free-goal5 needs 11 expansions: a 1 ms planning limit leaves no plan
    missed = api.score_library(
        LIBRARY, [FREE / "goal5.yaml"], time_limit_s=1e-3, failure_penalty_s=123.0
    )
    [m] = missed.scores
    assert m.status != "solved" and m.reached == 0 and m.time_to_goal_s is None
    assert m.score_s == m.penalty_s == 123.0 and missed.goals_reached == 0


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        ([], "--suite"),
        (["--suite", "{d}/nowhere"], "--suite"),
        (["--suite", "{free}/goal1.yaml", "--failure-penalty", "-1"], "--failure-penalty"),
        (["--suite", "{free}/goal1.yaml", "--out", "{d}/a-file"], "--out"),
        (["--suite", "{root}/scenarios/superball/goal1.yaml"], "robot"),
    ],
)
def test_bad_input_is_one_line_exit_1_and_writes_nothing(tmp_path, args, fragment):
    (tmp_path / "a-file").write_text("x")
    subs = {"{d}": str(tmp_path), "{free}": str(FREE), "{root}": str(ROOT)}
    for key, value in subs.items():
        args = [a.replace(key, value) for a in args]
    out = [] if "--out" in args else ["--out", str(tmp_path / "out")]
    result = CliRunner().invoke(main, ["library", "score", str(LIBRARY), *args, *out])
    lines = result.stderr.strip().splitlines()
    assert result.exit_code == 1, (result.exit_code, result.output)
    assert len(lines) == 1 and lines[0].startswith("error: "), lines
    assert fragment.lower() in lines[0].lower(), lines[0]
    assert not (tmp_path / "out").exists() and (tmp_path / "a-file").read_text() == "x"
