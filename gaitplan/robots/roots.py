"""The robot's roots: how it hangs from the world, found from the compiled MJCF, and how it is
moved rigidly to a pose on the floor.

A body attached to the world is one of:

- a **free root**: one free joint (the Ant, the hexapod; SUPERball has six);
- a **planar root**: exactly two slide joints whose axes span the floor plane and one hinge with
  a vertical axis, in any order (Gymnasium's Swimmer: slide x, slide y, yaw);
- **scenery**: no joint at all (it never moves; e.g. the floor's own bodies).

Anything else (a ball joint, a slide along z, a hinge about a horizontal axis at the root, a
single slide) cannot be placed at a scenario's start pose and is refused with the joint names.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from gaitplan.errors import InputError

__all__ = ["PlanarRoot", "Roots", "find_roots", "move_roots"]

AXIS_TOL = 1e-6  # |z| of a slide axis / |x|, |y| of a hinge axis counted as zero


@dataclass(frozen=True)
class PlanarRoot:
    """A root body with slide, slide, hinge(z) joints: ids of the body and its three joints."""

    body: int
    slides: tuple[int, int]
    hinge: int


@dataclass(frozen=True)
class Roots:
    """The movable roots of a model: free joints' ids and planar roots."""

    free_joints: tuple[int, ...]
    planar: tuple[PlanarRoot, ...]

    def bodies(self, model: mujoco.MjModel) -> set[int]:
        """Ids of the root bodies (children of the world that move)."""
        return {int(model.jnt_bodyid[j]) for j in self.free_joints} | {p.body for p in self.planar}


def _joint_names(model: mujoco.MjModel, joints) -> str:
    return ", ".join(model.joint(int(j)).name or f"#{int(j)}" for j in joints)


def _world_axis(model: mujoco.MjModel, body: int, joint: int) -> np.ndarray:
    """The joint's axis in the world frame at the model's reference pose (the root's parent is
    the world, so the body's own orientation is enough)."""
    rot = np.empty(9)
    mujoco.mju_quat2Mat(rot, model.body_quat[body])
    return rot.reshape(3, 3) @ model.jnt_axis[joint]


def find_roots(model: mujoco.MjModel, where: str) -> Roots:
    """The model's roots; InputError naming the joints of a root that cannot be placed."""
    free, planar = [], []
    for body in range(1, model.nbody):
        if int(model.body_parentid[body]) != 0:
            continue
        joints = [j for j in range(model.njnt) if int(model.jnt_bodyid[j]) == body]
        if not joints:
            continue
        kinds = [int(model.jnt_type[j]) for j in joints]
        if kinds == [mujoco.mjtJoint.mjJNT_FREE]:
            free.append(joints[0])
            continue
        root = _planar(model, body, joints)
        if root is None:
            raise InputError(
                f"{where}: body {model.body(body).name!r} hangs from the world by joints "
                f"{_joint_names(model, joints)}, which cannot be placed at a start pose; a root "
                f"needs one free joint, or two slides spanning the floor plane and one hinge "
                f"about z (any order)"
            )
        planar.append(root)
    if not free and not planar:
        raise InputError(
            f"{where}: the MJCF has no movable root (no free joint, no slide-slide-hinge root)"
        )
    return Roots(tuple(free), tuple(planar))


def _planar(model: mujoco.MjModel, body: int, joints: list[int]) -> PlanarRoot | None:
    slides = [j for j in joints if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_SLIDE]
    hinges = [j for j in joints if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE]
    if len(joints) != 3 or len(slides) != 2 or len(hinges) != 1:
        return None
    a, b = (_world_axis(model, body, j) for j in slides)
    h = _world_axis(model, body, hinges[0])
    horizontal = abs(a[2]) < AXIS_TOL and abs(b[2]) < AXIS_TOL
    spanning = abs(a[0] * b[1] - a[1] * b[0]) > AXIS_TOL
    vertical = abs(h[0]) < AXIS_TOL and abs(h[1]) < AXIS_TOL
    # a hinge before a slide turns the slide with it: it still moves in the floor plane
    return (
        PlanarRoot(body, (slides[0], slides[1]), hinges[0])
        if (horizontal and spanning and vertical)
        else None
    )


def move_roots(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    roots: Roots,
    centre_xy: np.ndarray,
    delta_rad: float,
    target_xy: np.ndarray,
) -> None:
    """Move every root rigidly in `data`: rotate by `delta_rad` about z through `centre_xy`,
    then translate the centre to `target_xy` (m); world-frame velocities rotate with it."""
    c, s = np.cos(delta_rad), np.sin(delta_rad)
    rot = np.array([[c, -s], [s, c]])
    qz = np.array([np.cos(delta_rad / 2), 0.0, 0.0, np.sin(delta_rad / 2)])
    for j in roots.free_joints:
        a, v = model.jnt_qposadr[j], model.jnt_dofadr[j]
        data.qpos[a : a + 2] = rot @ (data.qpos[a : a + 2] - centre_xy) + target_xy
        quat = np.empty(4)
        mujoco.mju_mulQuat(quat, qz, data.qpos[a + 3 : a + 7].copy())
        data.qpos[a + 3 : a + 7] = quat
        data.qvel[v : v + 2] = rot @ data.qvel[v : v + 2]
    for root in roots.planar:
        _move_planar(model, data, root, rot, delta_rad, centre_xy, target_xy)


def _move_planar(model, data, root: PlanarRoot, rot, delta_rad, centre_xy, target_xy) -> None:
    """Solve the planar root's three joint values (and slide speeds) for the moved body frame.

    The hinge adds `delta_rad` to the yaw whatever the joint order (its axis is vertical); with
    the hinge set, the body origin is affine in the two slide values, so one 2×2 solve places it.
    """
    body, hinge = root.body, root.hinge
    _positions(model, data)
    target = rot @ (data.xpos[body, :2] - centre_xy) + target_xy
    jacp = np.zeros((3, model.nv))
    mujoco.mj_jacBody(model, data, jacp, None, body)
    velocity = rot @ (jacp[:2] @ data.qvel)  # the body origin's world velocity, turned
    sign = 1.0 if _world_axis(model, body, hinge)[2] > 0 else -1.0
    data.qpos[model.jnt_qposadr[hinge]] += sign * delta_rad
    adr = [int(model.jnt_qposadr[j]) for j in root.slides]
    dof = [int(model.jnt_dofadr[j]) for j in root.slides]
    mujoco.mj_kinematics(model, data)
    base = data.xpos[body, :2].copy()
    columns = []
    for a in adr:
        data.qpos[a] += 1.0
        mujoco.mj_kinematics(model, data)
        columns.append(data.xpos[body, :2] - base)
        data.qpos[a] -= 1.0
    step = np.linalg.solve(np.stack(columns, axis=1), target - base)
    for a, d in zip(adr, step):
        data.qpos[a] += d
    _positions(model, data)
    jacp[:] = 0.0
    mujoco.mj_jacBody(model, data, jacp, None, body)
    others = jacp[:2] @ data.qvel - jacp[:2][:, dof] @ data.qvel[dof]
    data.qvel[dof] = np.linalg.solve(jacp[:2][:, dof], velocity - others)


def _positions(model: mujoco.MjModel, data: mujoco.MjData) -> None:
    """Body frames and the dof axes the Jacobians read (no collisions, no forces)."""
    mujoco.mj_kinematics(model, data)
    mujoco.mj_comPos(model, data)
