"""Robot definition files: the built-ins, every refusal (one line naming file and key), the Ant."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml
from click.testing import CliRunner

from gaitplan.cli import main
from gaitplan.errors import InputError
from gaitplan.robots import ROBOTS, get_robot
from gaitplan.robots.file import load_robot_file

ROOT = Path(__file__).resolve().parents[1]
ANT = ROOT / "scenarios" / "ant" / "robot.yaml"
SNAKE_FILE = ROOT / "gaitplan" / "robots" / "snake7.yaml"


def test_built_in_robots_come_from_their_files_with_the_shipped_hashes():
    # the shipped libraries store these; a change here means rebuilding them
    assert get_robot("snake7").model_hash() == "1b382ca87397e487"
    assert get_robot("superball").model_hash() == "3bcc2639f8edc7d1"
    for name in ("snake7", "superball"):
        spec = get_robot(name)
        assert spec.source == "built-in"
        assert spec.definition_file.endswith(f"gaitplan/robots/{name}.yaml")


def _snake_file(tmp_path: Path, edit) -> Path:
    raw = yaml.safe_load(SNAKE_FILE.read_text())
    raw["name"] = "snake-copy"
    raw["mjcf"] = str(SNAKE_FILE.parent / "snake7.xml")
    edit(raw)
    path = tmp_path / "robot.yaml"
    path.write_text(yaml.safe_dump(raw))
    return path


def _drop(key):
    return lambda raw: raw.pop(key)


def _set(*keys_and_value):
    *keys, value = keys_and_value

    def edit(raw):
        node = raw
        for k in keys[:-1]:
            node = node[k]
        node[keys[-1]] = value

    return edit


BAD = [
    (_drop("actuators"), "actuators is missing"),
    (_drop("stability"), "stability is missing"),
    (_set("actuators", 2, "j99"), "actuators[2] 'j99' is not an actuator of the MJCF"),
    (_set("reference_bodies", 0, "link99"), "reference_bodies[0] 'link99' is not a body"),
    (_set("params", 0, "low", 3.0), "params[0] low 3 must be below high 2"),
    (_set("params", 2, "default", 0.9), "params[2] default 0.9 is outside the bounds [0, 0.5]"),
    (_set("cpg", "kind", "wiggle"), "cpg.kind 'wiggle' is not a known CPG kind"),
    (_set("mjcf", "no-such.xml"), "mjcf 'no-such.xml' is not a file"),
    (
        _set("mjcf", {"package": "no_such_package_xyz", "resource": "a.xml"}),
        "mjcf.package 'no_such_package_xyz' is not importable",
    ),
    (_set("timestep_s", 0.005), "timestep_s is not a robot file key: the step is the MJCF's"),
    (_set("integrator", "RK4"), "integrator: the model runs implicitfast, the file says RK4"),
    (_set("yaw_rate_bin_edges_deg_s", [0.0, -1.0]), "yaw_rate_bin_edges_deg_s must be strictly"),
    (_set("params", 0, "name", "dphi"), "params names must be unique"),
    (
        _set("short_primitive_durations_s", [0.5, 1.0]),
        "short_primitive_durations_s [0.5, 1.0] must be ascending, each shorter than",
    ),
    (
        _set("short_primitive_durations_s", [0.25]),
        "short_primitive_durations_s[0] 0.25 must be a whole number of samples",
    ),
]


@pytest.mark.parametrize(("edit", "expected"), BAD, ids=[e for _, e in BAD])
def test_bad_robot_files_get_one_line_naming_file_and_key(tmp_path, edit, expected):
    path = _snake_file(tmp_path, edit)
    with pytest.raises(InputError) as exc:
        load_robot_file(path)
    message = str(exc.value)
    assert message.startswith(str(path)), message
    assert expected in message, message
    assert "\n" not in message


@pytest.mark.parametrize(
    ("edit", "expected"),
    [
        (_set("params", 0, "name", "freq"), "params: cpg.kind snake-double-chain takes nu, dphi"),
        (_set("actuators", ["j1", "j2"]), "actuators: cpg.kind snake-double-chain drives 6"),
    ],
)
def test_a_cpg_kind_refuses_other_parameters_naming_file_and_key(tmp_path, edit, expected):
    from gaitplan.cpg import make_cpg

    path = _snake_file(tmp_path, edit)
    with pytest.raises(InputError) as exc:
        make_cpg(load_robot_file(path))
    assert str(exc.value).startswith(str(path.resolve())) and expected in str(exc.value)


def test_an_mjcf_that_does_not_compile_keeps_mujocos_message_on_one_line(tmp_path):
    xml = tmp_path / "broken.xml"
    xml.write_text(
        '<mujoco><worldbody><geom type="sphere" size="-1" bogus="1"/></worldbody></mujoco>'
    )
    path = _snake_file(tmp_path, _set("mjcf", str(xml)))
    with pytest.raises(InputError) as exc:
        load_robot_file(path)
    message = str(exc.value)
    assert message.startswith(f"{path}: mjcf does not load: ") and "bogus" in message, message
    assert "\n" not in message


def test_the_cli_refuses_a_bad_robot_file_with_exit_1(tmp_path):
    path = _snake_file(tmp_path, _set("cpg", "kind", "wiggle"))
    result = CliRunner().invoke(main, ["evaluate", "--robot", str(path), "--json"])
    assert result.exit_code == 1
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and str(path) in lines[0] and "cpg.kind" in lines[0], result.output


def test_network_expressions_are_checked_when_the_file_is_read(tmp_path):
    raw = yaml.safe_load(ANT.read_text())
    raw["mjcf"] = {"package": "gymnasium", "resource": "envs/mujoco/assets/ant.xml"}
    for text, said in (
        ("__import__('os').getcwd()", "only numbers, parameter names"),
        ("A_hip.real", "only numbers, parameter names"),
        ("A_hop * 2", "unknown name 'A_hop'"),
        ("A_hip *", "is not an arithmetic expression"),
    ):
        raw["cpg"]["network"]["oscillators"][0]["amplitude"] = text
        path = tmp_path / "ant.yaml"
        path.write_text(yaml.safe_dump(raw))
        with pytest.raises(InputError) as exc:
            load_robot_file(path)
        assert "cpg.network.oscillators[0].amplitude" in str(exc.value) and said in str(exc.value)


def test_a_file_robot_resolves_by_path_and_then_by_name():
    spec = get_robot(str(ANT))
    assert spec.name == "ant" and spec.source == "file"
    assert get_robot("ant") is spec and ROBOTS["ant"] is spec
    assert get_robot("robot.yaml", base_dir=ANT.parent) is spec


def test_ant_model_edits_make_pd_servos_with_the_files_gains():
    spec = get_robot(str(ANT))
    model = spec.load_model()
    hip = model.actuator("hip_1").id
    assert model.actuator_gainprm[hip, 0] == 60.0
    assert list(model.actuator_biasprm[hip, :3]) == [0.0, -60.0, -6.0]
    assert list(model.actuator_forcerange[hip]) == [-150.0, 150.0]  # the motor's gear x ctrl
    np.testing.assert_allclose(
        model.actuator_ctrlrange[model.actuator("ankle_2").id], np.deg2rad([-70, -30]), atol=1e-6
    )
    assert model.sensor("com_torso").dim[0] == 3


def test_ant_moves_forward_under_its_default_gait():
    result = CliRunner().invoke(main, ["evaluate", "--robot", str(ANT), "--json"])
    assert result.exit_code == 0, result.output
    outcome = json.loads(result.output)
    assert outcome["forward_velocity_m_s"] >= 0.2, outcome
    assert not outcome["diverged"] and not outcome["tipped"]


def test_ant_steer_turns_it_the_way_its_doc_says():
    from gaitplan.evaluate import Evaluator

    spec = get_robot(str(ANT))
    evaluator = Evaluator(spec)
    left = evaluator.evaluate(spec.params_from_mapping({"steer": -0.8}), seed=0)
    right = evaluator.evaluate(spec.params_from_mapping({"steer": 0.8}), seed=0)
    assert left.yaw_rate_deg_s > 5.0 and right.yaw_rate_deg_s < -5.0


def test_a_library_for_another_robot_file_is_refused(tmp_path):
    from gaitplan.errors import LibraryFormatError
    from gaitplan.library import load_library

    library = ROOT / "libraries" / "ant_boknn.json"
    assert load_library(library, spec=get_robot(str(ANT))).robot == "ant"
    raw = yaml.safe_load(ANT.read_text())
    raw["drive"]["kp_N_m_rad"] = 80.0
    other = tmp_path / "robot.yaml"
    other.write_text(yaml.safe_dump(raw))
    with pytest.raises(LibraryFormatError, match="model_hash"):
        load_library(library, spec=load_robot_file(other))


def test_a_second_file_may_not_take_a_registered_name(tmp_path):
    raw = yaml.safe_load(ANT.read_text())
    other = tmp_path / "robot.yaml"
    other.write_text(yaml.safe_dump(raw))
    get_robot(str(ANT))
    with pytest.raises(InputError, match="robot name 'ant' is taken"):
        get_robot(str(other))


@pytest.mark.slow
def test_the_ant_solves_its_goal_scenario_in_mujoco(tmp_path):
    out = tmp_path / "result.json"
    result = CliRunner().invoke(
        main,
        [
            "solve",
            str(ANT.parent / "goal.yaml"),
            "--rrd",
            str(tmp_path / "a.rrd"),
            "--out",
            str(out),
        ],
    )
    assert result.exit_code == 0, result.output
    executed = json.loads(out.read_text())["executed"]
    assert executed["reached_goal"] and not executed["collided"]


def test_importing_the_robots_reads_no_robot_until_one_is_asked_for(tmp_path):
    """`import gaitplan.robots` reads no robot file (nor compiles its MJCF); the first
    `get_robot` of a built-in reads that one alone, and a robot file may not take the name of
    a built-in that has not been read yet."""
    import shutil
    import subprocess
    import sys

    import gaitplan.robots

    here = Path(gaitplan.robots.__file__).parent
    for name in ("snake7.yaml", "snake7.xml"):
        shutil.copy(here / name, tmp_path / name)
    code = (
        "import gaitplan.robots as r\n"
        "from gaitplan.errors import InputError\n"
        "assert r.ROBOTS == {}, r.ROBOTS\n"
        "assert r.get_robot('superball') is r.get_robot('superball')\n"
        "assert set(r.ROBOTS) == {'superball'} and 'snake7' in r.robot_names()\n"
        "try:\n"
        f"    r.get_robot({str(tmp_path / 'snake7.yaml')!r})\n"
        "except InputError as exc:\n"
        "    print(exc)\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "robot name 'snake7' is taken by the built-in robot" in proc.stdout
