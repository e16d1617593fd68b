"""Worlds in files: a library records its world, a scenario names one, solve checks they agree."""

from __future__ import annotations

import json

import pytest
import yaml

from gaitplan.errors import LibraryFormatError, ScenarioError
from gaitplan.library import load_library
from gaitplan.library.format import library_from_dict
from gaitplan.plan import load_problem, load_scenario
from gaitplan.worlds import EARTH, load_world

LIBRARY = "libraries/snake7_boknn.json"


def _scenario(tmp_path, world=None, library=LIBRARY) -> str:
    raw = yaml.safe_load(open("scenarios/free/goal1.yaml"))
    raw["library"] = str(__import__("pathlib").Path(library).resolve())
    if world is not None:
        raw["world"] = world
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(raw))
    return str(path)


def test_a_library_without_world_was_learned_on_earth():
    lib = load_library(LIBRARY)
    assert lib.world is None
    assert lib.learned_in.world_hash() == EARTH.world_hash()
    assert "world" not in lib.to_dict()


def test_a_library_keeps_its_world_record_and_refuses_a_wrong_hash():
    raw = json.load(open(LIBRARY))
    raw["world"] = load_world("moon").record()
    lib = library_from_dict(raw, "moon.json")
    assert lib.learned_in.gravity_m_s2 == 1.62
    assert lib.to_dict()["world"] == raw["world"]
    raw["world"] = {**raw["world"], "world_hash": "0" * 16}
    with pytest.raises(LibraryFormatError, match="world_hash"):
        library_from_dict(raw, "moon.json")
    raw["world"] = {**load_world("moon").record(), "colour": "grey"}
    with pytest.raises(LibraryFormatError, match="colour"):
        library_from_dict(raw, "moon.json")


def test_a_scenario_names_its_world(tmp_path):
    assert load_scenario("scenarios/free/goal1.yaml").world == EARTH
    assert load_scenario(_scenario(tmp_path, "mars")).world.gravity_m_s2 == 3.71
    inline = {"gravity": 2.0, "terrain": {"amplitude_m": 0.02, "wavelength_m": 0.5}}
    assert load_scenario(_scenario(tmp_path, inline)).world.terrain.amplitude_m == 0.02
    (tmp_path / "w.yaml").write_text("gravity: moon\n")
    assert load_scenario(_scenario(tmp_path, "w.yaml")).world.gravity_m_s2 == 1.62


@pytest.mark.parametrize(
    "world, fragment",
    [
        ("jupiter", "world: world 'jupiter' is neither a preset"),
        ({"gravity": -9.81}, "gravity"),
        ({"friction": {"sliding": -1}}, "friction.sliding must be >= 0"),
        ({"terrain": {"amplitude_m": -1, "wavelength_m": 1}}, "terrain.amplitude_m"),
        ({"terrain": {"amplitude_m": 0.1, "wavelength_m": 0}}, "terrain.wavelength_m"),
        ({"sky": "blue"}, "sky"),
        ("missing.yaml", "missing.yaml"),
    ],
)
def test_bad_scenario_worlds_are_one_line_errors(tmp_path, world, fragment):
    with pytest.raises(ScenarioError) as exc:
        load_scenario(_scenario(tmp_path, world))
    assert fragment in str(exc.value)
    assert "\n" not in str(exc.value)


def test_solve_refuses_a_library_of_another_world_unless_allowed(tmp_path):
    path = _scenario(tmp_path, "moon")
    with pytest.raises(ScenarioError) as exc:
        load_problem(path)
    message = str(exc.value)
    assert "learned in world earth" in message and "moon" in message
    assert "--allow-world-mismatch" in message and "\n" not in message
    problem = load_problem(path, allow_world_mismatch=True)
    assert problem.world_mismatch["library"] == "earth"
    assert problem.world_mismatch["scenario"] == "moon"
    assert load_problem(_scenario(tmp_path)).world_mismatch is None


@pytest.mark.slow
def test_solve_cli_refuses_then_records_a_world_mismatch(tmp_path):
    from click.testing import CliRunner

    from gaitplan.cli import main

    path = _scenario(tmp_path, "moon")
    refused = CliRunner().invoke(main, ["solve", path, "--rrd", str(tmp_path / "a.rrd")])
    assert refused.exit_code == 1
    assert len(refused.stderr.strip().splitlines()) == 1
    assert "--allow-world-mismatch" in refused.stderr
    out = tmp_path / "r.json"
    argv = [
        "solve",
        path,
        "--allow-world-mismatch",
        "--out",
        str(out),
        "--rrd",
        str(tmp_path / "b.rrd"),
    ]
    allowed = CliRunner().invoke(main, argv)
    assert allowed.exit_code in (0, 2), allowed.output
    recorded = json.loads(out.read_text())["world_mismatch"]
    assert recorded["library"] == "earth" and recorded["scenario"] == "moon"
