"""Central Pattern Generators: parameter vector -> open-loop actuator setpoints.

A robot names its CPG kind; the kinds are one registry (`gaitplan.robots.cpg_kinds`, where the
robot files are checked against it): the two built-in robot-specific kinds, the general
phase-oscillator network (`network.NetworkCPG`, described in the robot file), and any kind an
installed package registers in the entry-point group ``gaitplan.cpgs``. Each kind's factory
(``SnakeCPG.for_robot``, …) is called with the `RobotSpec` and returns a CPG: ``n_outputs``,
``state_size``, ``rest_setpoints()``, ``initial_state(rng)``, ``run(state0, params, n_steps,
dt_s)``.
"""

from __future__ import annotations

from gaitplan.cpg.network import NetworkCPG
from gaitplan.cpg.oscillators import OscillatorDrive, OscillatorNetwork, oscillator_output
from gaitplan.cpg.snake import SnakeCPG
from gaitplan.cpg.superball import SuperballCPG
from gaitplan.errors import InputError
from gaitplan.robots.cpg_kinds import CPG_ENTRY_POINT_GROUP, cpg_kind, cpg_kind_names
from gaitplan.robots.spec import RobotSpec


def make_cpg(spec: RobotSpec):
    """The CPG of a robot (its kind `RobotSpec.cpg`, from the registry); InputError naming the
    robot file and key if the kind is unknown or takes other parameters or actuators."""
    where = spec.definition_file or spec.name
    cpg = cpg_kind(spec.cpg, where)(spec)
    names = tuple(getattr(cpg, "param_names", spec.param_names))
    if names != spec.param_names:
        raise InputError(
            f"{where}: params: cpg.kind {spec.cpg} takes {', '.join(names)}, "
            f"got {', '.join(spec.param_names)}"
        )
    if cpg.n_outputs != len(spec.actuators):
        raise InputError(
            f"{where}: actuators: cpg.kind {spec.cpg} drives {cpg.n_outputs} actuators, "
            f"got {len(spec.actuators)}"
        )
    return cpg


__all__ = [
    "CPG_ENTRY_POINT_GROUP",
    "NetworkCPG",
    "OscillatorDrive",
    "OscillatorNetwork",
    "SnakeCPG",
    "SuperballCPG",
    "cpg_kind_names",
    "make_cpg",
    "oscillator_output",
]
