"""Fuzzing every file loader: any input gives a valid object or the project's input error, never
another exception (hypothesis). Inputs are random bytes, random JSON/YAML values, and valid files
with one leaf replaced, one key removed or one key added."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gaitplan.errors import GaitplanError
from gaitplan.library import load_library
from gaitplan.plan import load_scenario
from gaitplan.robots.file import load_robot_file
from gaitplan.worlds import load_world

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = yaml.safe_load((ROOT / "scenarios" / "goal8.yaml").read_text())
LIBRARY = json.loads((ROOT / "libraries" / "snake7_boknn.json").read_text())

FUZZ = settings(
    max_examples=60,
    database=None,  # no .hypothesis folder in the working directory
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)

leaves = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(min_value=-(2**70), max_value=2**70),
    st.floats(allow_nan=False),
    st.text(max_size=20),
)
values = st.recursive(
    leaves,
    lambda inner: st.one_of(
        st.lists(inner, max_size=4), st.dictionaries(st.text(max_size=8), inner, max_size=4)
    ),
    max_leaves=12,
)


def _paths(value, prefix=()):
    """Every key path into a parsed document (dict keys and list indices)."""
    yield prefix
    if isinstance(value, dict):
        for k, v in value.items():
            yield from _paths(v, (*prefix, k))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from _paths(v, (*prefix, i))


def _mutated(document, data, under: tuple = ()) -> object:
    """`document` with one leaf replaced, one key removed or one added, below `under`."""
    doc = json.loads(json.dumps(document))
    paths = [p for p in _paths(doc) if len(p) > len(under) and p[: len(under)] == under]
    path = data.draw(st.sampled_from(paths))
    parent = doc
    for part in path[:-1]:
        parent = parent[part]
    action = data.draw(st.sampled_from(["replace", "remove", "add"]))
    if action == "replace":
        parent[path[-1]] = data.draw(values)
    elif action == "remove":
        del parent[path[-1]]
    elif isinstance(parent, dict):
        parent[data.draw(st.text(min_size=1, max_size=8))] = data.draw(values)
    else:
        parent.append(data.draw(values))
    return doc


def _loads_or_input_error(load, path: Path) -> None:
    try:
        load(path)
    except GaitplanError as exc:
        assert "\n" not in str(exc)
        assert len(str(exc)) < 1000


@FUZZ
@given(st.binary(max_size=300))
def test_random_bytes_never_crash_the_loaders(tmp_path, raw):
    path = tmp_path / "input.yaml"
    path.write_bytes(raw)
    _loads_or_input_error(load_scenario, path)
    _loads_or_input_error(load_library, path)
    _loads_or_input_error(load_world, path)
    _loads_or_input_error(load_robot_file, path)


@pytest.mark.slow
@FUZZ
@given(values)
def test_random_documents_never_crash_the_loaders(tmp_path, value):
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(value))
    (tmp_path / "l.json").write_text(json.dumps(value))
    _loads_or_input_error(load_scenario, tmp_path / "s.yaml")
    _loads_or_input_error(load_library, tmp_path / "l.json")
    _loads_or_input_error(load_world, tmp_path / "s.yaml")
    _loads_or_input_error(load_robot_file, tmp_path / "s.yaml")


@pytest.mark.slow
@FUZZ
@given(st.data())
def test_mutated_scenarios_load_or_fail_in_one_line(tmp_path, data):
    doc = _mutated(SCENARIO, data)
    doc["library"] = str(ROOT / "libraries" / "snake7_boknn.json")
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump(doc))
    _loads_or_input_error(load_scenario, path)


WORLD = {
    "gravity": "moon",
    "friction": {"sliding": 0.8, "torsional": 0.005, "rolling": 0.0001},
    "terrain": {"amplitude_m": 0.05, "wavelength_m": 1.0, "seed": 0, "size_m": 4.0},
}


@pytest.mark.slow
@FUZZ
@given(st.data())
def test_mutated_worlds_load_or_fail_in_one_line(tmp_path, data):
    path = tmp_path / "w.yaml"
    path.write_text(yaml.safe_dump(_mutated(WORLD, data)))
    _loads_or_input_error(load_world, path)


@pytest.mark.slow
@FUZZ
@given(st.data())
def test_mutated_libraries_load_or_fail_in_one_line(tmp_path, data):
    path = tmp_path / "l.json"
    path.write_text(json.dumps(_mutated(LIBRARY, data)))
    _loads_or_input_error(load_library, path)


@pytest.mark.slow
@pytest.mark.parametrize(
    "text",
    [
        "a: &a [1]\nb: &b [*a, *a, *a]\nc: [*b, *b, *b]\n",  # alias bomb
        "name: x\nname: y\n",  # duplicate key
        "a: " + "[" * 6000 + "]" * 6000 + "\n",  # 6,000 levels deep
        "\ufeffname: goal8\n",  # UTF-8 byte-order mark, then not a scenario
    ],
    ids=["alias-bomb", "duplicate-key", "deep", "bom"],
)
def test_hostile_yaml_is_one_line(tmp_path, text):
    path = tmp_path / "s.yaml"
    path.write_text(text)
    with pytest.raises(GaitplanError) as exc:
        load_scenario(path)
    assert "\n" not in str(exc.value) and str(path) in str(exc.value)


@pytest.mark.slow
@FUZZ
@given(st.data())
def test_mutated_switch_tables_load_or_fail_in_one_line(tmp_path, data):
    assert LIBRARY["schema_version"] == 2  # the shipped library has a switch table to damage
    path = tmp_path / "l.json"
    path.write_text(json.dumps(_mutated(LIBRARY, data, under=("switch",))))
    _loads_or_input_error(load_library, path)


ROBOT = yaml.safe_load((ROOT / "gaitplan" / "robots" / "snake7.yaml").read_text())
ROBOT["mjcf"] = str(ROOT / "gaitplan" / "robots" / "snake7.xml")
NETWORK_ROBOT = {  # the same snake driven by a phase-oscillator network: expressions to damage
    **ROBOT,
    "cpg": {
        "kind": "phase-oscillator-network",
        "network": {
            "oscillators": [
                {"name": f"o{k}", "frequency_hz": "nu", "amplitude": "A_L * (1 + bias)"}
                for k in range(6)
            ],
            "couplings": [
                {"a": f"o{k}", "b": f"o{k + 1}", "phase_bias_rad": "dphi"} for k in range(5)
            ],
            "outputs": [{"actuator": f"j{k + 1}", "oscillator": f"o{k}"} for k in range(6)],
        },
    },
}


@pytest.mark.slow
@FUZZ
@given(st.data(), st.sampled_from([ROBOT, NETWORK_ROBOT]))
def test_mutated_robot_files_load_or_fail_in_one_line(tmp_path, data, robot):
    """A robot file with one leaf replaced, one key removed or added: a RobotSpec (its MJCF
    compiled, its names checked) or InputError naming the file, never another exception."""
    path = tmp_path / "robot.yaml"
    path.write_text(yaml.safe_dump(_mutated(robot, data)))
    _loads_or_input_error(load_robot_file, path)
