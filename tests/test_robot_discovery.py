"""Shipped robot files (scenarios/*/robot.yaml) are found by name; every "unknown robot" names
the way to point at a file."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from click.testing import CliRunner

from gaitplan.cli import main
from gaitplan.errors import InputError, LibraryFormatError, ScenarioError
from gaitplan.library.format import load_library
from gaitplan.plan.scenario import scenario_from_dict
from gaitplan.robots import get_robot, robot_names
from gaitplan.robots.shipped import CHECKOUT, shipped_robot_files

ROOT = Path(__file__).resolve().parents[1]
POINTER = "--robot path/to/robot.yaml"


def test_every_shipped_robot_file_is_found_by_its_name():
    files = shipped_robot_files()
    assert CHECKOUT == ROOT
    assert files["ant"] == ROOT / "scenarios/ant/robot.yaml"
    on_disk = sorted(ROOT.glob("scenarios/*/robot.yaml"))
    assert sorted(files.values()) == on_disk


def test_ant_by_name_is_the_file_robot():
    pytest.importorskip("gymnasium")
    spec = get_robot("ant")
    assert spec.source == "file"
    assert spec.definition_file == str(ROOT / "scenarios/ant/robot.yaml")
    assert get_robot(str(ROOT / "scenarios/ant/robot.yaml")) is spec


def test_robots_lists_the_shipped_ant_and_show_reads_its_library():
    pytest.importorskip("gymnasium")
    result = CliRunner().invoke(main, ["robots", "--json"])
    assert result.exit_code == 0, result.output
    names = [s["name"] for s in json.loads(result.output)]
    assert {"snake7", "superball", "ant"} <= set(names)
    shown = CliRunner().invoke(main, ["show", str(ROOT / "libraries/ant_boknn.json")])
    assert shown.exit_code == 0, shown.output
    assert "robot ant" in shown.output and "12/12 bins" in shown.output


def test_unknown_robot_says_how_to_point_at_a_file():
    with pytest.raises(InputError, match="unknown robot 'snake9'; expected one of ") as err:
        get_robot("snake9")
    names = robot_names()  # built-in, plugin, shipped, and files other tests have read
    assert {"snake7", "superball", *shipped_robot_files()} <= set(names) and "ant" in names
    assert f"expected one of {', '.join(names)} or" in str(err.value)
    assert POINTER in str(err.value)
    result = CliRunner().invoke(main, ["evaluate", "--robot", "snake9"])
    assert result.exit_code == 1
    assert result.output.count("\n") == 1 and POINTER in result.output


def test_library_of_unknown_robot_says_how_to_point_at_a_file(tmp_path):
    d = json.loads((ROOT / "libraries/snake7_mc.json").read_text())
    d["robot"] = "snake9"
    path = tmp_path / "lib.json"
    path.write_text(json.dumps(d))
    with pytest.raises(LibraryFormatError, match="robot 'snake9' is not a registered robot") as e:
        load_library(path)
    assert "gaitplan show LIBRARY --robot FILE" in str(e.value)


def test_scenario_of_unknown_robot_says_how_to_point_at_a_file():
    import yaml

    raw = yaml.safe_load((ROOT / "scenarios/goal8.yaml").read_text())
    raw["robot"] = "snake9"
    with pytest.raises(ScenarioError, match="robot: path/to/robot.yaml, relative to the scenario"):
        scenario_from_dict(raw, "s.yaml")
