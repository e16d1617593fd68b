"""What a control's parameter vector means to the robot: the one place that knows the drives."""

from __future__ import annotations

from enum import StrEnum

import mujoco
import numpy as np

from gaitplan.evaluate.simulator import RobotSimulator
from gaitplan.robots.spec import RobotSpec


class Drive(StrEnum):
    """CPG: params are CPG parameters, the CPG turns them into servo setpoints. TORQUE: params are
    constant joint torques in N·m, applied with the position servos turned into motors."""

    CPG = "cpg"
    TORQUE = "torque"


def prepare_model(drive: Drive, model: mujoco.MjModel, spec: RobotSpec) -> None:
    """Make `model`'s actuators take what `drive` sends (torque: servos become motors)."""
    if drive is Drive.TORQUE:
        _servos_to_motors(model, spec)


def actuator_values(
    drive: Drive,
    simulator: RobotSimulator,
    cpg_state: np.ndarray,
    params: np.ndarray,
    n_steps: int,
) -> tuple[np.ndarray, np.ndarray]:
    """Values for the spec's actuators ``(B, n_steps, n_actuators)`` that apply each row of
    `params` ``(B, n_params)`` (or one ``(n_params,)``, B = 1) for `n_steps` physics steps from
    `cpg_state` ``(n_cpg,)``, and the CPG states after them ``(B, n_cpg)``. Each row is what
    that row alone gives (`run_each`)."""
    params = np.atleast_2d(np.asarray(params, dtype=float))
    if drive is Drive.TORQUE:
        ends = np.broadcast_to(cpg_state, (len(params), len(cpg_state)))
        return np.broadcast_to(params[:, None, :], (len(params), n_steps, params.shape[1])), ends
    return simulator.cpg.run_each(cpg_state, params, n_steps, simulator.dt_s)


def _servos_to_motors(model: mujoco.MjModel, spec: RobotSpec) -> None:
    """Turn the spec's position servos into torque motors (ctrl in N·m, within forcerange)."""
    for name in spec.actuators:
        a = model.actuator(name).id
        model.actuator_gainprm[a, :] = 0.0
        model.actuator_gainprm[a, 0] = 1.0
        model.actuator_biasprm[a, :] = 0.0
        model.actuator_ctrlrange[a] = model.actuator_forcerange[a]
        model.actuator_ctrllimited[a] = 1
