"""Central Pattern Generators: parameter vector -> open-loop actuator setpoints.

CPG kinds are a small registry: the two built-in robot-specific kinds, the general
phase-oscillator network (`network.NetworkCPG`, described in the robot file), and any kind an
installed package registers in the entry-point group ``gaitplan.cpgs`` (its object is called with
the `RobotSpec` and returns a CPG: ``n_outputs``, ``state_size``, ``rest_setpoints()``,
``initial_state(rng)``, ``run(state0, params, n_steps, dt_s)``).
"""

from __future__ import annotations

from collections.abc import Callable
from functools import cache
from importlib.metadata import entry_points

from gaitplan.cpg.network import NetworkCPG
from gaitplan.cpg.oscillators import OscillatorDrive, OscillatorNetwork, oscillator_output
from gaitplan.cpg.snake import SnakeCPG
from gaitplan.cpg.superball import SuperballCPG
from gaitplan.errors import InputError
from gaitplan.robots.file import BUILT_IN_CPG_KINDS, CPG_ENTRY_POINT_GROUP
from gaitplan.robots.spec import RobotSpec

BUILT_IN_KINDS: dict[str, Callable[[RobotSpec], object]] = {
    "snake-double-chain": lambda spec: SnakeCPG(),
    "superball-ring-and-sides": lambda spec: SuperballCPG(),
    "phase-oscillator-network": lambda spec: NetworkCPG(
        spec.cpg_network, spec.param_names, spec.default_params
    ),
}


assert tuple(BUILT_IN_KINDS) == BUILT_IN_CPG_KINDS  # the robot files' kinds, implemented here


@cache
def _plugin_kinds() -> dict[str, Callable[[RobotSpec], object]]:
    kinds = {}
    for ep in entry_points(group=CPG_ENTRY_POINT_GROUP):
        if ep.name in BUILT_IN_KINDS:
            raise InputError(f"CPG plugin {ep.value}: kind {ep.name!r} is built in")
        try:
            kinds[ep.name] = ep.load()
        except Exception as exc:
            raise InputError(f"CPG plugin {ep.name} ({ep.value}) does not load: {exc}") from None
    return kinds


def cpg_kinds() -> dict[str, Callable[[RobotSpec], object]]:
    """Every known CPG kind: built in, then from the ``gaitplan.cpgs`` entry points."""
    return {**BUILT_IN_KINDS, **_plugin_kinds()}


def make_cpg(spec: RobotSpec):
    """The CPG of a robot (its kind `RobotSpec.cpg`, from the registry); InputError naming the
    robot file and key if the kind is unknown or takes other parameters or actuators."""
    where = spec.definition_file or spec.name
    kinds = cpg_kinds()
    try:
        factory = kinds[spec.cpg]
    except KeyError:
        raise InputError(
            f"{where}: cpg.kind {spec.cpg!r} is not a known CPG kind; "
            f"expected one of {', '.join(sorted(kinds))}"
        ) from None
    cpg = factory(spec)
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
    "BUILT_IN_KINDS",
    "CPG_ENTRY_POINT_GROUP",
    "NetworkCPG",
    "OscillatorDrive",
    "OscillatorNetwork",
    "SnakeCPG",
    "SuperballCPG",
    "cpg_kinds",
    "make_cpg",
    "oscillator_output",
]
