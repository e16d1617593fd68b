"""The CPG kinds a robot file may name (`cpg.kind`), in one registry.

Each kind is an entry point: a name and a reference ``module:callable`` to its factory, which is
called with the `RobotSpec` and returns the CPG (``n_outputs``, ``state_size``,
``rest_setpoints()``, ``initial_state(rng)``, ``run(state0, params, n_steps, dt_s)``). The
built-in kinds refer to `gaitplan.cpg`; installed packages add kinds in the entry-point group
``gaitplan.cpgs``. A robot file is checked against the names here when it is read; a factory is
imported only when a CPG is made (`gaitplan.cpg.make_cpg`), so this stage stays left of the CPGs.
"""

from __future__ import annotations

from functools import cache
from importlib.metadata import EntryPoint, entry_points

from gaitplan.errors import InputError

__all__ = ["CPG_ENTRY_POINT_GROUP", "NETWORK_KIND", "check_cpg_kind", "cpg_kind", "cpg_kind_names"]

CPG_ENTRY_POINT_GROUP = "gaitplan.cpgs"
NETWORK_KIND = "phase-oscillator-network"  # the general network a robot file describes
_BUILT_IN = {
    "snake-double-chain": "gaitplan.cpg.snake:SnakeCPG.for_robot",
    "superball-ring-and-sides": "gaitplan.cpg.superball:SuperballCPG.for_robot",
    NETWORK_KIND: "gaitplan.cpg.network:NetworkCPG.for_robot",
}


@cache
def _kinds() -> dict[str, EntryPoint]:
    kinds = {
        name: EntryPoint(name, value, CPG_ENTRY_POINT_GROUP) for name, value in _BUILT_IN.items()
    }
    for ep in entry_points(group=CPG_ENTRY_POINT_GROUP):
        if ep.name in _BUILT_IN:
            raise InputError(f"CPG plugin {ep.value}: kind {ep.name!r} is built in")
        kinds[ep.name] = ep
    return kinds


def cpg_kind_names() -> tuple[str, ...]:
    """Every known CPG kind: built in, then from the ``gaitplan.cpgs`` entry points."""
    return tuple(_kinds())


def check_cpg_kind(name: str, where: str) -> EntryPoint:
    """Kind `name`'s entry point; InputError naming `where` (the robot file) if it is unknown."""
    kinds = _kinds()
    if name not in kinds:
        raise InputError(
            f"{where}: cpg.kind {name!r} is not a known CPG kind; "
            f"expected one of {', '.join(sorted(kinds))}"
        )
    return kinds[name]


def cpg_kind(name: str, where: str):
    """The factory of kind `name`, imported now (`check_cpg_kind`; InputError too if its
    plugin does not load)."""
    ep = check_cpg_kind(name, where)
    try:
        return ep.load()
    except Exception as exc:
        raise InputError(f"CPG plugin {name} ({ep.value}) does not load: {exc}") from None
