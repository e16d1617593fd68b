"""The Ant's body length: tip-to-tip extent of its geoms along the torso's x axis at rest (m).

    python scenarios/ant/body_length.py

"Rest" is the evaluator's cached rest state (settled `rest_settle_s` at the rest setpoints).
Each capsule counts with its two end caps, the torso sphere with its radius.
"""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np

from gaitplan.evaluate.simulator import STATE_SPEC, RobotSimulator
from gaitplan.robots import get_robot


def body_length_m(robot_file: Path) -> float:
    simulator = RobotSimulator(get_robot(str(robot_file)))
    model, data = simulator.model, mujoco.MjData(simulator.model)
    mujoco.mj_setState(model, data, simulator.rest_state, STATE_SPEC)
    mujoco.mj_forward(model, data)
    xs = []
    for g in range(model.ngeom):
        if model.geom_bodyid[g] == 0:  # the floor
            continue
        radius = model.geom_size[g, 0]
        capsule = model.geom_type[g] == mujoco.mjtGeom.mjGEOM_CAPSULE
        half = model.geom_size[g, 1] if capsule else 0.0
        axis = data.geom_xmat[g].reshape(3, 3)[:, 2]
        for end in (data.geom_xpos[g] - half * axis, data.geom_xpos[g] + half * axis):
            xs += [end[0] - radius, end[0] + radius]
    return float(np.ptp(xs))


if __name__ == "__main__":
    print(f"{body_length_m(Path(__file__).with_name('robot.yaml')):.3f} m")
