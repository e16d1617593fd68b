"""The MjSpec edits a robot file states (`ModelEdits`), applied to its MJCF: never silent.

Each edit is one function here; `edited_mjcf` applies them in a fixed order and returns MjSpec's
XML, which is what the simulator and the planner's world both compile.
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from pathlib import Path

import mujoco
import numpy as np

from gaitplan.errors import InputError
from gaitplan.files import note_input, read_bytes
from gaitplan.robots.network import ModelEdits, PDServos

__all__ = ["edited_mjcf", "mjcf_error_line", "mjcf_files"]

MAX_MJCF_FILES = 10_000  # an MJCF and what it includes and loads (a model of many meshes)
_ASSET_TAGS = {"mesh": "meshdir", "skin": "meshdir", "hfield": "meshdir", "texture": "texturedir"}

INTEGRATORS = {
    "Euler": mujoco.mjtIntegrator.mjINT_EULER,
    "RK4": mujoco.mjtIntegrator.mjINT_RK4,
    "implicit": mujoco.mjtIntegrator.mjINT_IMPLICIT,
    "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
}


def mjcf_error_line(exc: Exception) -> str:
    """MuJoCo's error message on one line."""
    return " ".join(str(exc).split())


def mjcf_files(mjcf_path: Path) -> list[Path]:
    """The MJCF file and every file it names, as MuJoCo resolves them: ``<include>``s
    (recursively) relative to the MJCF's folder, meshes, skins, height fields and textures
    relative to it and the compiler's meshdir/texturedir; each is an input of the running
    command (`gaitplan.files.note_input`). A missing file or one that does not parse adds
    nothing (MuJoCo's own message reports it when the model loads); a FIFO or device is
    InputError (MuJoCo would block reading it)."""
    base = Path(os.path.abspath(mjcf_path)).parent
    dirs = {"meshdir": "", "texturedir": ""}
    found, todo = [Path(os.path.abspath(mjcf_path))], [Path(os.path.abspath(mjcf_path))]
    while todo and len(found) < MAX_MJCF_FILES:
        path = todo.pop()
        try:
            root = ET.fromstring(read_bytes(path))
        except InputError:
            if path.exists() and not path.is_file():
                raise
            continue
        except ET.ParseError:
            continue
        for element in root.iter():
            if element.tag == "compiler":
                assetdir = element.get("assetdir")
                for key in dirs:
                    dirs[key] = element.get(key, assetdir if assetdir is not None else dirs[key])
            name = element.get("file")
            if name is None or element.tag not in ("include", *_ASSET_TAGS):
                continue
            folder = "" if element.tag == "include" else dirs[_ASSET_TAGS[element.tag]]
            path = Path(os.path.abspath(base / folder / name))
            if path not in found:
                found.append(path)
                if element.tag == "include":
                    todo.append(path)
                else:
                    note_input(path)
    return found


def names_files(mjcf_path: Path) -> bool:
    """Whether the MJCF includes or loads other files (then only MjSpec resolves them right)."""
    return len(mjcf_files(mjcf_path)) > 1


def load_mjspec(mjcf_path: Path, source: str) -> mujoco.MjSpec:
    """The robot's MJCF as an MjSpec, from its file so includes resolve relative to it, with
    its mesh and texture folders made absolute so its XML (`to_xml`) compiles from anywhere."""
    try:
        mj = mujoco.MjSpec.from_file(str(mjcf_path))
    except Exception as exc:  # MuJoCo raises ValueError with a multi-line message
        raise InputError(f"{source}: mjcf does not load: {mjcf_error_line(exc)}") from None
    mj.meshdir = os.path.join(mj.modelfiledir, mj.meshdir)  # an absolute meshdir stays
    mj.texturedir = os.path.join(mj.modelfiledir, mj.texturedir)
    return mj


def edited_mjcf(
    mjcf_path: Path,
    edits: ModelEdits,
    actuators: Sequence[str],
    reference_bodies: Sequence[str],
    source: str,
) -> str:
    """The MJCF at `mjcf_path` after `edits` (on the robot's actuators and bodies), as XML."""
    mj = load_mjspec(mjcf_path, source)
    if edits is not None:
        if edits.name_actuators_after_joints:
            _name_actuators_after_joints(mj)
        if edits.pd_servos is not None:
            _pd_servos(mj, edits.pd_servos, actuators, source)
        if edits.add_reference_sensors:
            for body in reference_bodies:
                _add_frame_sensor(mj, mujoco.mjtSensor.mjSENS_FRAMEPOS, f"com_{body}", body)
                _add_frame_sensor(mj, mujoco.mjtSensor.mjSENS_FRAMEXAXIS, f"xaxis_{body}", body)
                _add_frame_sensor(mj, mujoco.mjtSensor.mjSENS_FRAMEZAXIS, f"up_{body}", body)
        if edits.timestep_s is not None:
            mj.option.timestep = edits.timestep_s
        if edits.integrator is not None:
            mj.option.integrator = INTEGRATORS[edits.integrator]
    try:
        mj.compile()
    except Exception as exc:
        raise InputError(f"{source}: mjcf does not compile: {mjcf_error_line(exc)}") from None
    return mj.to_xml()


def _name_actuators_after_joints(mj: mujoco.MjSpec) -> None:
    """Give every unnamed joint actuator its joint's name (Gymnasium's Ant names none)."""
    for act in mj.actuators:
        if not act.name and act.trntype == mujoco.mjtTrn.mjTRN_JOINT:
            act.name = act.target


def _pd_servos(mj: mujoco.MjSpec, pd: PDServos, actuators: Sequence[str], source: str) -> None:
    """Turn the robot's actuators (torque motors on hinge joints) into PD position servos."""
    by_name = {a.name: a for a in mj.actuators}
    joints = {j.name: j for j in mj.joints}
    for name in actuators:
        act = by_name.get(name)
        if act is None or act.trntype != mujoco.mjtTrn.mjTRN_JOINT or act.target not in joints:
            raise InputError(
                f"{source}: model_edits.pd_servos: actuator {name!r} is not a joint actuator"
            )
        limit = pd.torque_limit_N_m
        if limit is None:
            limit = abs(float(act.gear[0])) * float(np.max(np.abs(act.ctrlrange)))
        joint = joints[act.target]
        act.gear[0] = 1.0
        act.gaintype = mujoco.mjtGain.mjGAIN_FIXED
        act.gainprm[:3] = [pd.kp_N_m_rad, 0.0, 0.0]
        act.biastype = mujoco.mjtBias.mjBIAS_AFFINE
        act.biasprm[:3] = [0.0, -pd.kp_N_m_rad, -pd.kd_N_m_s_rad]
        act.dyntype = mujoco.mjtDyn.mjDYN_NONE
        act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
        act.forcerange = [-limit, limit]
        if joint.range[0] < joint.range[1]:
            act.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
            act.ctrlrange = _joint_range_rad(mj, joint)
        else:
            act.ctrllimited = mujoco.mjtLimited.mjLIMITED_FALSE


def _joint_range_rad(mj: mujoco.MjSpec, joint) -> list[float]:
    low, high = float(joint.range[0]), float(joint.range[1])
    if mj.compiler.degree:
        low, high = np.deg2rad(low), np.deg2rad(high)
    return [low, high]


def _add_frame_sensor(mj: mujoco.MjSpec, kind: mujoco.mjtSensor, name: str, body: str) -> None:
    mj.add_sensor(
        name=name,
        type=kind,
        objtype=mujoco.mjtObj.mjOBJ_BODY
        if kind == mujoco.mjtSensor.mjSENS_FRAMEPOS
        else mujoco.mjtObj.mjOBJ_XBODY,
        objname=body,
    )
