"""The MjSpec edits a robot file states (`ModelEdits`), applied to its MJCF: never silent.

Each edit is one function here; `edited_mjcf` applies them in a fixed order and returns MjSpec's
XML, which is what the simulator and the planner's world both compile. Asset files (meshes,
textures, heightfields, skins) are given absolute paths and includes are resolved relative to
the MJCF, so that XML compiles from any working directory.

Drives are checked against what the actuators are (`actuator_kind`): PD servos and the torque
drive are made from torque motors (joint or tendon transmission), position servos must be the
MJCF's own position actuators.
"""

from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from pathlib import Path

import mujoco
import numpy as np

from gaitplan.errors import InputError
from gaitplan.files import note_input, read_bytes
from gaitplan.robots import mujoco_log  # noqa: F401  (MuJoCo's warnings: no MUJOCO_LOG.TXT)
from gaitplan.robots.network import ModelEdits, PDServos

__all__ = [
    "actuator_kind",
    "actuators_removed_with",
    "edited_mjcf",
    "mjcf_error_line",
    "mjcf_files",
    "model_files",
]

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


def model_files(mjcf_path: Path, source: str) -> list[Path]:
    """Every file besides `mjcf_path` that its model reads (`mjcf_files`: included MJCFs and
    asset files), sorted: what the model hash covers beside the MJCF itself."""
    first, *rest = mjcf_files(mjcf_path)
    return sorted(rest)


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
        if edits.remove_bodies:
            remove_bodies(mj, edits.remove_bodies, reference_bodies, source)
        if edits.pd_servos is not None or edits.torque_fraction:
            _check_actuators_exist(mj, actuators, edits, source)
        if edits.pd_servos is not None:
            _pd_servos(mj, edits.pd_servos, actuators, source)
        if edits.torque_fraction:
            _torque_fraction(mj, actuators, source)
        if edits.add_reference_sensors:
            _check_bodies_exist(mj, reference_bodies, source)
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


def actuator_kind(gaintype, biastype, dyntype, gainprm, biasprm) -> str:
    """What an actuator is, from its gain, bias and dynamics (an MjSpec's or a model's)."""
    if int(dyntype) != int(mujoco.mjtDyn.mjDYN_NONE):
        return "actuator with activation dynamics (a muscle, filter or integrator)"
    if int(gaintype) != int(mujoco.mjtGain.mjGAIN_FIXED):
        return "actuator with a non-fixed gain"
    if int(biastype) == int(mujoco.mjtBias.mjBIAS_NONE):
        return "torque motor"
    if int(biastype) == int(mujoco.mjtBias.mjBIAS_AFFINE):
        kp, b0, b1, b2 = float(gainprm[0]), float(biasprm[0]), float(biasprm[1]), float(biasprm[2])
        if kp > 0 and b0 == 0 and math.isclose(b1, -kp, rel_tol=1e-9):
            return "position servo"
        if b1 == 0 and b2 < 0:
            return "velocity servo"
    return "general actuator"


def _kind_of(act) -> str:
    return actuator_kind(act.gaintype, act.biastype, act.dyntype, act.gainprm, act.biasprm)


def missing_actuator(name: str, index: int, n_unnamed: int, naming: bool, where: str) -> str:
    """The one line for `actuators[index]` naming no actuator of the MJCF."""
    hint = ""
    if n_unnamed and not naming:
        hint = (
            f" (the MJCF has {n_unnamed} unnamed actuators: "
            f"model_edits.name_actuators_after_joints: true names each after its joint)"
        )
    return f"{where}: actuators[{index}] {name!r} is not an actuator of the MJCF{hint}"


def _check_actuators_exist(mj, actuators: Sequence[str], edits: ModelEdits, source: str) -> None:
    names = {a.name for a in mj.actuators}
    unnamed = sum(1 for a in mj.actuators if not a.name)
    for i, name in enumerate(actuators):
        if name not in names:
            raise InputError(
                missing_actuator(name, i, unnamed, edits.name_actuators_after_joints, source)
            )


def _check_bodies_exist(mj: mujoco.MjSpec, bodies: Sequence[str], source: str) -> None:
    known = [b.name for b in mj.bodies if b.name and b.name != "world"]
    for i, name in enumerate(bodies):
        if mj.body(name) is None:
            raise InputError(
                f"{source}: reference_bodies[{i}] {name!r} is not a body of the MJCF; "
                f"expected one of {', '.join(known[:20])}{' ...' if len(known) > 20 else ''}"
            )


def _motor(mj: mujoco.MjSpec, name: str, drive: str, source: str):
    """The actuator `name`, a torque motor on a joint or a tendon; InputError otherwise."""
    act = next(a for a in mj.actuators if a.name == name)
    kind = _kind_of(act)
    if kind != "torque motor":
        other = (
            " (drive.kind position-servos drives it as it is)" if kind == "position servo" else ""
        )
        raise InputError(
            f"{source}: drive.kind {drive}: actuator {name!r} is a {kind}, "
            f"not a torque motor{other}"
        )
    if act.trntype not in (mujoco.mjtTrn.mjTRN_JOINT, mujoco.mjtTrn.mjTRN_TENDON):
        raise InputError(
            f"{source}: drive.kind {drive}: actuator {name!r} acts through a "
            f"{act.trntype.name.removeprefix('mjTRN_').lower()}; expected a joint or a tendon"
        )
    return act


def _pd_servos(mj: mujoco.MjSpec, pd: PDServos, actuators: Sequence[str], source: str) -> None:
    """Turn the robot's actuators (torque motors on joints or tendons) into PD position servos;
    on a tendon the setpoint is its length (m) and the gains are per metre."""
    joints = {j.name: j for j in mj.joints}
    tendons = {t.name: t for t in mj.tendons}
    for name in actuators:
        act = _motor(mj, name, "pd-on-torque-motors", source)
        limit = pd.torque_limit_N_m
        if limit is None:
            limit = abs(float(act.gear[0])) * float(np.max(np.abs(act.ctrlrange)))
        if act.trntype == mujoco.mjtTrn.mjTRN_TENDON:
            joint = tendons[act.target]  # its range (m) limits the setpoint like a joint's
        else:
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


def _torque_fraction(mj: mujoco.MjSpec, actuators: Sequence[str], source: str) -> None:
    """The torque drive: each actuator a torque motor whose control is the fraction of its
    largest torque, in [-1, 1] (gear scaled by the control limit c, control range divided by c)."""
    for name in actuators:
        act = _motor(mj, name, "torque", source)
        if act.ctrllimited == mujoco.mjtLimited.mjLIMITED_FALSE or not (
            act.ctrlrange[0] < act.ctrlrange[1]
        ):
            raise InputError(
                f"{source}: drive.kind torque: actuator {name!r} has no control range, so a "
                f"torque fraction means nothing; give it ctrlrange or use pd-on-torque-motors"
            )
        c = float(np.max(np.abs(act.ctrlrange)))
        act.gear[0] = float(act.gear[0]) * c
        act.ctrlrange = [float(act.ctrlrange[0]) / c, float(act.ctrlrange[1]) / c]


def remove_bodies(
    mj: mujoco.MjSpec, names: Sequence[str], reference_bodies: Sequence[str], source: str
) -> list[str]:
    """Delete the bodies `names` with everything below them, and every actuator, sensor,
    contact pair/exclude, equality and keyframe that refers to them; the removed actuators'
    names."""
    removed: set[str] = set()
    for i, name in enumerate(names):
        body = mj.body(name)
        if body is None or name == "world":
            raise InputError(
                f"{source}: model_edits.remove_bodies[{i}] {name!r} is not a body of the MJCF"
            )
        if name in reference_bodies:
            raise InputError(
                f"{source}: model_edits.remove_bodies[{i}] {name!r} is a reference body; "
                f"the robot's pose is read from it"
            )
        removed.add(name)
        for kind in (
            mujoco.mjtObj.mjOBJ_BODY,
            mujoco.mjtObj.mjOBJ_JOINT,
            mujoco.mjtObj.mjOBJ_GEOM,
            mujoco.mjtObj.mjOBJ_SITE,
        ):
            removed |= {e.name for e in body.find_all(kind) if e.name}
    gone_actuators = [a for a in mj.actuators if a.target in removed]
    removed |= {a.name for a in gone_actuators if a.name}
    doomed = list(gone_actuators)
    doomed += [s for s in mj.sensors if s.objname in removed or s.refname in removed]
    doomed += [e for e in mj.excludes if removed & {e.bodyname1, e.bodyname2}]
    doomed += [p for p in mj.pairs if removed & {p.geomname1, p.geomname2}]
    doomed += [e for e in mj.equalities if removed & {e.name1, e.name2}]
    doomed += list(mj.keys)  # a keyframe's qpos no longer fits
    names_out = [a.name for a in gone_actuators]
    for element in doomed:
        mj.delete(element)
    for name in names:
        if mj.body(name) is not None:  # not already gone with a removed parent
            mj.delete(mj.body(name))
    return names_out


def actuators_removed_with(
    mjcf_path: Path,
    bodies: Sequence[str],
    naming: bool,
    reference_bodies: Sequence[str],
    source: str,
) -> set[str]:
    """Names of the actuators `model_edits.remove_bodies` removes with `bodies`."""
    mj = load_mjspec(mjcf_path, source)
    if naming:
        _name_actuators_after_joints(mj)
    return set(remove_bodies(mj, bodies, reference_bodies, source))


def _joint_range_rad(mj: mujoco.MjSpec, joint) -> list[float]:
    low, high = float(joint.range[0]), float(joint.range[1])
    if isinstance(joint, mujoco.MjsTendon):
        return [low, high]  # metres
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
