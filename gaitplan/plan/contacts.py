"""Obstacles that every robot geom collides with, whatever the robot's contype/conaffinity.

MuJoCo makes a contact between geoms a and b only if (contype_a & conaffinity_b) or
(contype_b & conaffinity_a). The planner's obstacle geoms carry every bit (`ALL_BITS`), so any
robot geom with a nonzero contype or conaffinity collides with them. A robot geom with both zero
(Gymnasium's Swimmer: all of them) would pass through; `make_obstacles_collide` gives each such
geom a contype bit no geom of the model uses, so it collides with the obstacles and with nothing
else (no other geom has that bit in its conaffinity: its physics is otherwise unchanged). A model
with contacts disabled, or without a spare bit, is refused with the geoms named.
"""

from __future__ import annotations

import mujoco
import numpy as np

from gaitplan.errors import InputError

ALL_BITS = 0x7FFFFFFF  # contype / conaffinity of the obstacle geoms (MuJoCo's are 32-bit ints)


def make_obstacles_collide(
    model: mujoco.MjModel, robot_geoms: np.ndarray, obstacle_geoms: np.ndarray, where: str
) -> str | None:
    """Edit `model` in place so every robot geom collides with every obstacle geom; a sentence
    saying what was changed (None: nothing needed), for the result and the recording."""
    if model.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_CONTACT:
        raise InputError(
            f'{where}: the MJCF disables contacts (<flag contact="disable"/>), so the planner '
            f"cannot see the robot touch an obstacle; enable them"
        )
    silent = [
        int(g) for g in robot_geoms if model.geom_contype[g] == 0 and model.geom_conaffinity[g] == 0
    ]
    if not silent:
        return None
    others = np.setdiff1d(np.arange(model.ngeom), obstacle_geoms)
    used = int(np.bitwise_or.reduce(model.geom_contype[others] | model.geom_conaffinity[others]))
    spare = [b for b in range(31) if not used & (1 << b)]
    names = ", ".join(_geom_name(model, g) for g in silent)
    if not spare:
        raise InputError(
            f"{where}: robot geoms {names} have contype = conaffinity = 0 and every contact bit "
            f"is taken, so the obstacles cannot be made to collide with them"
        )
    bit = spare[-1]
    model.geom_contype[silent] = 1 << bit
    # the broad phase filters bodies first, by the OR of their geoms' bits
    for body in set(int(b) for b in model.geom_bodyid[silent]):
        model.body_contype[body] |= 1 << bit
    return (
        f"{len(silent)} robot geoms with contype = conaffinity = 0 ({names}) were given "
        f"contype bit {bit}, used by no other geom, so that they collide with the obstacles"
    )


def _geom_name(model: mujoco.MjModel, g: int) -> str:
    name = model.geom(g).name
    return name if name else f"geom {g} of body {model.body(int(model.geom_bodyid[g])).name}"
