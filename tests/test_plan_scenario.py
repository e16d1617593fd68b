from __future__ import annotations

import pytest
import yaml
from click.testing import CliRunner

from gaitplan import ScenarioError
from gaitplan.cli import main
from gaitplan.plan import load_scenario

GOOD = {
    "name": "t",
    "robot": "snake7",
    "library": "LIB",
    "start": {"x": 0.0, "y": 0.0, "theta": 0.0},
    "goal": {"x": 2.0, "y": 0.0, "radius": 0.3},
    "bounds": {"xmin": -5.0, "xmax": 5.0, "ymin": -5.0, "ymax": 5.0},
    "obstacles": [{"type": "cylinder", "x": 1.0, "y": 1.0, "radius": 0.25, "height": 0.5}],
}


def write(tmp_path, data, library):
    text = yaml.safe_dump(data).replace("LIB", str(library))
    path = tmp_path / "s.yaml"
    path.write_text(text)
    return path


def test_shipped_scenarios_load_and_follow_the_layout():
    import math

    for k in range(1, 9):
        for folder, has_obstacles in (("scenarios", True), ("scenarios/free", False)):
            sc = load_scenario(f"{folder}/goal{k}.yaml")
            angle = math.degrees(math.atan2(sc.goal.y, sc.goal.x)) % 360
            assert abs(angle - 45 * (k - 1)) < 1e-3
            assert abs(math.hypot(sc.goal.x, sc.goal.y) - 3.0) < 1e-3 and sc.goal.radius_m == 0.3
            assert (sc.start.x, sc.start.y, sc.start.theta) == (0.0, 0.0, 0.0)
            assert bool(sc.obstacles) == has_obstacles
            assert sc.library_path.resolve().name == "snake7_boknn.json"
            if has_obstacles:  # the straight line to the goal is blocked
                blocked = any(
                    min(
                        math.hypot(c.x - s * sc.goal.x, c.y - s * sc.goal.y)
                        for s in [i / 100 for i in range(101)]
                    )
                    < c.radius_m
                    for c in sc.obstacles
                )
                assert blocked


def mutate(d, path, value):
    d = yaml.safe_load(yaml.safe_dump(d))
    target = d
    for key in path[:-1]:
        target = target[key]
    if value is KeyError:
        del target[path[-1]]
    else:
        target[path[-1]] = value
    return d


@pytest.mark.parametrize(
    "path, value, fragment",
    [
        (("goal",), KeyError, "goal is missing"),
        (("goal", "radius"), -1, "goal.radius must be > 0, got -1"),
        (("start", "x"), "zero", "start.x must be a finite number, got 'zero'"),
        (("robot",), "snake9", "robot 'snake9' is not a registered robot"),
        (("goal", "x"), 1.0, None),  # placeholder replaced below
        (("goal", "x"), 9.0, "goal (9, 0) lies outside the bounds"),
        (("colour",), "red", "colour is not a known key"),
        (
            ("obstacles",),
            [{"type": "box", "x": 0, "y": 0, "radius": 1, "height": 1}],
            "obstacles[0].type must be 'cylinder'",
        ),
    ],
)
def test_bad_scenarios_give_one_line_errors_and_exit_1(tmp_path, path, value, fragment):
    data = mutate(GOOD, path, value)
    if fragment is None:  # goal inside the obstacle
        data["goal"] = {"x": 1.0, "y": 1.0, "radius": 0.3}
        fragment = "goal lies inside obstacles[0]"
    scenario = write(tmp_path, data, "libraries/snake7_boknn.json")
    with pytest.raises(ScenarioError) as err:
        load_scenario(scenario)
    assert fragment in str(err.value) and str(scenario) in str(err.value)
    result = CliRunner().invoke(main, ["solve", str(scenario)])
    assert result.exit_code == 1
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0]


def test_start_inside_obstacle_is_rejected(tmp_path):
    data = mutate(
        GOOD,
        ("obstacles",),
        [{"type": "cylinder", "x": 0.05, "y": 0.0, "radius": 0.3, "height": 0.5}],
    )
    with pytest.raises(ScenarioError, match="start lies inside obstacles"):
        load_scenario(write(tmp_path, data, "x.json"))


def test_library_for_another_robot_or_missing_is_rejected(tmp_path):
    import json

    lib = json.loads(open("libraries/snake7_boknn.json").read())
    lib["model_hash"] = "feedfacefeedface"
    bad = tmp_path / "other.json"
    bad.write_text(json.dumps(lib))
    result = CliRunner().invoke(main, ["solve", str(write(tmp_path, GOOD, bad))])
    assert result.exit_code == 1 and "does not match the current snake7 model" in result.output
    result = CliRunner().invoke(main, ["solve", str(write(tmp_path, GOOD, tmp_path / "none.json"))])
    assert result.exit_code == 1 and "no such file" in result.output
