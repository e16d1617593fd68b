"""A damaged robot: the executed model with actuators dead, joints locked, cables cut, limbs gone.

`compile_damaged` builds the execution model of a disturbance's `Damage` from the world's MJCF.
Removed bodies are deleted through MjSpec with everything below them; MjSpec takes the
actuators of their joints along, and each comes back as a zero-gain placeholder on a site of the
first reference body, so the robot's actuator list (the CPG's outputs) is unchanged and the
outputs for the missing limb go nowhere. Every name is checked against the model first.
"""

from __future__ import annotations

import mujoco

from gaitplan.errors import InputError
from gaitplan.plan.disturbance import Damage
from gaitplan.robots.spec import RobotSpec
from gaitplan.worlds import World

PLACEHOLDER_SITE = "gaitplan_removed_limb"


def compile_damaged(xml: str, world: World, damage: Damage, spec: RobotSpec) -> mujoco.MjModel:
    """The model of `xml` in `world` with `damage` done to it."""
    mspec = mujoco.MjSpec.from_string(xml)
    if not world.is_default:
        world.apply(mspec)
    _check_names(mspec, damage, spec)
    for name in damage.removed_bodies:
        mspec.delete(mspec.body(name))
    left = {a.name for a in mspec.actuators}
    missing = [a for a in spec.actuators if a not in left]
    if missing:
        mspec.body(spec.reference_bodies[0]).add_site(name=PLACEHOLDER_SITE)
        for name in missing:
            mspec.add_actuator(
                name=name,
                trntype=mujoco.mjtTrn.mjTRN_SITE,
                target=PLACEHOLDER_SITE,
                gainprm=[0.0] * 10,
                biasprm=[0.0] * 10,
            )
    model = mspec.compile()
    for name in damage.dead_actuators:
        _kill(model, model.actuator(name).id)
    for name in damage.cut_tendons:
        t = model.tendon(name).id
        model.tendon_stiffness[t] = 0.0
        model.tendon_damping[t] = 0.0
        model.tendon_limited[t] = 0
        for a in range(model.nu):
            if (
                model.actuator_trntype[a] == mujoco.mjtTrn.mjTRN_TENDON
                and model.actuator_trnid[a, 0] == t
            ):
                _kill(model, a)
    for name in damage.locked_joints:
        j = model.joint(name).id
        q0 = float(model.qpos0[model.jnt_qposadr[j]])
        model.jnt_limited[j] = 1
        model.jnt_range[j] = (q0 - 1e-3, q0 + 1e-3)
    return model


def _kill(model: mujoco.MjModel, actuator: int) -> None:
    model.actuator_gainprm[actuator, :] = 0.0
    model.actuator_biasprm[actuator, :] = 0.0


def _check_names(mspec: mujoco.MjSpec, damage: Damage, spec: RobotSpec) -> None:
    kinds = (
        ("dead_actuators", [a.name for a in mspec.actuators]),
        ("locked_joints", [j.name for j in mspec.joints]),
        ("cut_tendons", [t.name for t in mspec.tendons]),
        ("removed_bodies", [b.name for b in mspec.bodies]),
    )
    for key, names in kinds:
        for name in getattr(damage, key):
            if name not in names:
                shown = ", ".join(n for n in names if n) or "none"
                raise InputError(
                    f"disturb: damage.{key}: robot {spec.name} has no {name!r}; expected one "
                    f"of {shown}",
                    "disturb",
                )
    for name in damage.removed_bodies:
        if name in spec.reference_bodies or name == "world":
            raise InputError(
                f"disturb: damage.removed_bodies: {name!r} is a reference body of {spec.name} "
                "(its pose is the robot's); remove a limb instead",
                "disturb",
            )
