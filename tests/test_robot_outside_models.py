"""What an outside model needs, each stated and checked: drives against actuator kinds, constant
outputs, bodies removed, includes resolved relative to the MJCF, every file the model reads in
its hash, MuJoCo's log kept out of the working directory, and messages that name the cause."""

from __future__ import annotations

import json
import os
from pathlib import Path

import mujoco
import numpy as np
import pytest
import yaml
from click.testing import CliRunner
from PIL import Image

from gaitplan.api import evaluate_gait
from gaitplan.cli import main
from gaitplan.cpg import make_cpg
from gaitplan.errors import GaitplanError, InputError
from gaitplan.evaluate import RobotSimulator
from gaitplan.library import load_library
from gaitplan.robots import get_robot
from gaitplan.robots.file import load_robot_file

ROOT = Path(__file__).resolve().parents[1]
SWIMMER = ROOT / "scenarios" / "swimmer" / "robot.yaml"
HEXAPOD = ROOT / "scenarios" / "hexapod" / "robot.yaml"


def _variant(tmp_path: Path, source: Path, name: str, edit) -> Path:
    raw = yaml.safe_load(source.read_text())
    raw["name"] = name
    if isinstance(raw["mjcf"], str):
        raw["mjcf"] = str(source.parent / raw["mjcf"])
    edit(raw)
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(raw, sort_keys=False))
    return path


def _refusal(path: Path) -> str:
    with pytest.raises(InputError) as info:
        load_robot_file(path)
    message = str(info.value)
    assert message.startswith(str(path)) and "\n" not in message, message
    return message


# ------------------------------------------------------------------ drives


def test_position_servos_on_torque_motors_are_refused_naming_the_drives_that_fit(tmp_path):
    def edit(raw):
        raw["drive"] = {"kind": "position-servos"}

    message = _refusal(_variant(tmp_path, SWIMMER, "sw-servo", edit))
    assert "drive.kind position-servos: actuators[0] 'motor1_rot' is a torque motor" in message
    assert "pd-on-torque-motors" in message and "torque" in message


def test_pd_servos_on_position_servos_are_refused(tmp_path):
    def edit(raw):
        raw["drive"] = {"kind": "pd-on-torque-motors", "kp_N_m_rad": 5.0, "kd_N_m_s_rad": 0.1}

    message = _refusal(_variant(tmp_path, HEXAPOD, "hex-pd", edit))
    assert "actuator 'lf_hip' is a position servo, not a torque motor" in message
    assert "drive.kind position-servos drives it as it is" in message


def test_the_torque_drive_makes_the_cpg_output_a_fraction_of_each_motors_torque(tmp_path):
    def edit(raw):
        raw["drive"] = {"kind": "torque"}

    spec = load_robot_file(_variant(tmp_path, SWIMMER, "sw-torque", edit))
    model = spec.load_model()
    for name in spec.actuators:
        a = model.actuator(name)
        assert a.biastype[0] == mujoco.mjtBias.mjBIAS_NONE  # still a motor
        assert np.allclose(a.ctrlrange, [-1.0, 1.0]) and np.isclose(a.gear[0], 150.0)
    out = get_robot(str(spec.definition_file))
    sim = RobotSimulator(out)
    n = sim.steps(spec.settle_duration_s + spec.measure_duration_s)
    params = out.params_from_mapping({"A": 0.5})
    trace = sim.rollout(sim.rest_state, sim.cpg.initial_state()[None], params, n).trace
    assert not trace.diverged[0]
    assert np.hypot(*(trace.reference_xy_m[0, -1] - trace.reference_xy_m[0, 0])) > 0.3  # it swims


def test_pd_servos_on_a_tendon_motor_servo_the_tendon_length(tmp_path):
    (tmp_path / "arm.xml").write_text(
        """<mujoco><compiler angle="radian"/><worldbody><geom name="floor" type="plane" size="5 5 .1"/>
        <body name="base" pos="0 0 0.2"><freejoint/><geom type="box" size=".2 .2 .05"/>
          <body name="arm" pos=".2 0 0"><joint name="j" axis="0 1 0" range="-1 1"/>
            <geom type="capsule" fromto="0 0 0 .2 0 0" size=".02"/></body></body></worldbody>
        <tendon><fixed name="t" range="-0.5 0.5"><joint joint="j" coef="0.5"/></fixed></tendon>
        <actuator><motor name="m" tendon="t" gear="3" ctrlrange="-1 1"/></actuator></mujoco>"""
    )
    raw = yaml.safe_load(SWIMMER.read_text())
    raw.update(
        name="tendon-arm",
        mjcf="arm.xml",
        integrator="Euler",
        actuators=["m"],
        drive={"kind": "pd-on-torque-motors", "kp_N_m_rad": 100.0, "kd_N_m_s_rad": 1.0},
        model_edits={"add_reference_sensors": True},
        reference_bodies=["base"],
    )
    raw["cpg"]["network"] = {
        "oscillators": [{"name": "o", "frequency_hz": "nu", "amplitude": "A"}],
        "outputs": [{"actuator": "m", "oscillator": "o", "offset": "turn"}],
    }
    (tmp_path / "arm.yaml").write_text(yaml.safe_dump(raw))
    spec = load_robot_file(tmp_path / "arm.yaml")
    model = spec.load_model()
    assert np.allclose(model.actuator("m").ctrlrange, [-0.5, 0.5])  # the tendon's range, m
    data = mujoco.MjData(model)
    data.ctrl[0] = -0.3  # the arm up
    for _ in range(3000):
        mujoco.mj_step(model, data)
    assert abs(data.ten_length[0] + 0.3) < 0.02


def test_a_constant_output_is_its_offset_and_takes_no_gain(tmp_path):
    spec = get_robot(str(HEXAPOD))
    cpg = make_cpg(spec)
    params = spec.params_from_mapping({"ankle_offset": 0.25})[None]
    setpoints, _ = cpg.run(cpg.initial_state()[None], params, 200, 0.004)
    ankles = [i for i, a in enumerate(spec.actuators) if a.endswith("_ankle")]
    assert np.allclose(setpoints[0][:, ankles], 0.25)  # held, whatever the oscillators do
    hips = [i for i, a in enumerate(spec.actuators) if a.endswith("_hip")]
    assert np.ptp(setpoints[0][:, hips]) > 0.1

    def edit(raw):
        raw["cpg"]["network"]["outputs"][2]["gain"] = 2.0

    message = _refusal(_variant(tmp_path, HEXAPOD, "hex-gain", edit))
    assert "cpg.network.outputs" in message and "gain needs an oscillator" in message


# ------------------------------------------------------------------ remove_bodies


def test_removing_a_hexapod_leg_removes_its_actuators_and_it_still_walks(tmp_path):
    def edit(raw):
        raw["model_edits"] = {"remove_bodies": ["lf_coxa"]}

    spec = load_robot_file(_variant(tmp_path, HEXAPOD, "hexapod-5-legs", edit))
    assert len(spec.actuators) == 15 and not any(a.startswith("lf_") for a in spec.actuators)
    assert [o.actuator for o in spec.cpg_network.outputs] == list(spec.actuators)
    model = spec.load_model()
    assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "lf_tibia") == -1
    assert model.nu == 15
    outcome = evaluate_gait(get_robot(str(spec.definition_file)))
    assert outcome.forward_velocity_m_s > 0.1  # five legs still walk (0.205 m/s measured)
    whole = evaluate_gait(get_robot(str(HEXAPOD)))
    assert outcome.forward_velocity_m_s < whole.forward_velocity_m_s


@pytest.mark.parametrize(
    ("bodies", "said"),
    [
        (["lf_knee"], "model_edits.remove_bodies[0] 'lf_knee' is not a body of the MJCF"),
        (["torso"], "model_edits.remove_bodies[0] 'torso' is a reference body"),
    ],
)
def test_remove_bodies_refuses_what_it_cannot_remove(tmp_path, bodies, said):
    def edit(raw):
        raw["model_edits"] = {"remove_bodies": bodies}

    assert said in _refusal(_variant(tmp_path, HEXAPOD, "hex-bad-removal", edit))


# ------------------------------------------------------------------ includes, hash, log


def _included_model(folder: Path) -> Path:
    (folder / "parts").mkdir(parents=True)
    hexapod = (ROOT / "scenarios" / "hexapod" / "hexapod.xml").read_text()
    start, end = hexapod.index("<actuator>"), hexapod.index("</actuator>") + len("</actuator>")
    (folder / "parts" / "actuators.xml").write_text(f"<mujoco>{hexapod[start:end]}</mujoco>")
    main_xml = hexapod[:start] + '<include file="parts/actuators.xml"/>' + hexapod[end:]
    # an asset file under the compiler's texturedir, used by the floor's material
    (folder / "textures").mkdir()
    Image.new("RGB", (8, 8), (200, 120, 40)).save(folder / "textures" / "floor.png")
    main_xml = main_xml.replace(
        '<compiler angle="radian" autolimits="true"/>',
        '<compiler angle="radian" autolimits="true" texturedir="textures"/>',
    ).replace(
        '<material name="grid" texture="grid" texrepeat="40 40"/>',
        '<texture name="file" type="2d" file="floor.png"/>'
        '<material name="grid" texture="file" texrepeat="40 40"/>',
    )
    (folder / "hexapod.xml").write_text(main_xml)
    raw = yaml.safe_load(HEXAPOD.read_text())
    raw["name"] = "hexapod-included"
    (folder / "robot.yaml").write_text(yaml.safe_dump(raw, sort_keys=False))
    return folder / "robot.yaml"


@pytest.mark.parametrize("edited", [False, True], ids=["no-edits", "with-edits"])
def test_includes_resolve_relative_to_the_mjcf_from_any_working_directory(
    tmp_path, monkeypatch, edited
):
    path = _included_model(tmp_path / "model")
    if edited:
        raw = yaml.safe_load(path.read_text())
        raw["model_edits"] = {"timestep_s": 0.005}  # an edit that changes nothing
        path.write_text(yaml.safe_dump(raw, sort_keys=False))
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    spec = load_robot_file(path)
    assert spec.load_model().nu == 18
    before = spec.model_hash()
    assert spec.load_model().ntex >= 2  # the texture file was read
    included = tmp_path / "model" / "parts" / "actuators.xml"
    included.write_text(included.read_text().replace('kp="8.0"', 'kp="9.0"'))
    after_include = load_robot_file(path).model_hash()
    assert after_include != before  # the included file is in the hash
    Image.new("RGB", (8, 8), (10, 10, 10)).save(tmp_path / "model" / "textures" / "floor.png")
    assert load_robot_file(path).model_hash() != after_include  # and so is the asset file


def test_mujoco_warnings_write_no_log_into_the_working_directory(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    import gaitplan.robots  # noqa: F401  (installs the handler)

    model = mujoco.MjModel.from_xml_string(
        '<mujoco><worldbody><body><freejoint/><geom size=".1"/></body></worldbody></mujoco>'
    )
    data = mujoco.MjData(model)
    data.qvel[0] = np.nan
    mujoco.mj_step(model, data)  # "Nan, Inf or huge value in QVEL": a MuJoCo warning
    assert data.warning[mujoco.mjtWarning.mjWARN_BADQVEL].number == 1
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists()


# ------------------------------------------------------------------ messages


def test_a_missing_package_names_the_package_and_this_python(tmp_path):
    def edit(raw):
        raw["mjcf"] = {"package": "no_such_package", "resource": "robot.xml"}

    message = _refusal(_variant(tmp_path, SWIMMER, "sw-pkg", edit))
    assert "mjcf.package 'no_such_package' is not importable" in message
    assert "pip install no-such-package" in message and "gaitplan[ant]" not in message


def test_unnamed_actuators_are_the_cause_the_message_names(tmp_path):
    def edit(raw):
        raw["model_edits"]["name_actuators_after_joints"] = False

    message = _refusal(_variant(tmp_path, SWIMMER, "sw-unnamed", edit))
    assert "actuators[0] 'motor1_rot' is not an actuator of the MJCF" in message
    assert "2 unnamed actuators: model_edits.name_actuators_after_joints: true" in message
    assert "pd_servos" not in message  # not a key of the file


def test_a_misspelt_reference_body_is_named_with_the_bodies_there_are(tmp_path):
    def edit(raw):
        raw["reference_bodies"] = ["torso", "head"]

    message = _refusal(_variant(tmp_path, SWIMMER, "sw-head", edit))
    assert (
        "reference_bodies[1] 'head' is not a body of the MJCF; expected one of torso, mid, back"
        in message
    )


@pytest.mark.parametrize("form", ["arguments", "--robot"])
def test_gaitplan_robots_lists_the_files_it_is_given(form):
    args = [str(SWIMMER), str(HEXAPOD)]
    if form == "--robot":
        args = ["--robot", args[0], "--robot", args[1]]
    result = CliRunner().invoke(main, ["robots", *args])
    assert result.exit_code == 0, result.output
    assert result.output.startswith("swimmer: ") and "\nhexapod: " in result.output
    assert "snake7" not in result.output


def test_gaitplan_robots_refuses_a_bad_file_with_one_line(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\n")
    result = CliRunner().invoke(main, ["robots", str(bad)])
    assert result.exit_code == 1
    assert len(result.output.strip().splitlines()) == 1 and str(bad) in result.output


def test_a_library_of_an_unknown_robot_hints_at_robot_file(tmp_path):
    raw = json.loads((ROOT / "libraries" / "ant_boknn.json").read_text())
    raw["robot"] = "gym-swimmer"
    library = tmp_path / "lib.json"
    library.write_text(json.dumps(raw))
    with pytest.raises(GaitplanError, match="gaitplan show LIBRARY --robot FILE"):
        load_library(library)
    result = CliRunner().invoke(main, ["show", str(library)])
    assert result.exit_code == 1 and "--robot FILE" in result.output
    assert os.path.exists(library)
