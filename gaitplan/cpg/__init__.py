"""Central Pattern Generators: parameter vector -> open-loop actuator setpoints."""

from __future__ import annotations

from gaitplan.cpg.oscillators import OscillatorDrive, OscillatorNetwork, oscillator_output
from gaitplan.cpg.snake import SnakeCPG
from gaitplan.cpg.superball import SuperballCPG
from gaitplan.errors import InputError

_CPGS = {"snake-double-chain": SnakeCPG, "superball-ring-and-sides": SuperballCPG}


def make_cpg(kind: str):
    """The CPG a robot spec names (`RobotSpec.cpg`)."""
    try:
        return _CPGS[kind]()
    except KeyError:
        raise InputError(f"unknown CPG kind {kind!r}; expected one of {', '.join(_CPGS)}") from None


__all__ = [
    "OscillatorDrive",
    "OscillatorNetwork",
    "SnakeCPG",
    "SuperballCPG",
    "make_cpg",
    "oscillator_output",
]
