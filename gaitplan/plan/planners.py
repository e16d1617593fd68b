"""The planners by name: informed A* (grid or euclidean heuristic) and plain A*, OMPL's RRT, KPIECE1 and EST, and SST.

A planner is a function of (physics propagator over a world, options) returning a
`SearchOutcome`; `register_planner` adds one. Each declares the optional knobs of
`PlannerOptions` it reads (`Planner.reads`, as OMPL's planners carry a ParamSet) and a one-line
summary: the solve request refuses a knob its planner ignores, and the CLI's help and choices
are generated from this registry. OMPL is imported only when an OMPL planner runs.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from gaitplan.errors import PlannerError
from gaitplan.plan.astar import run_astar
from gaitplan.plan.heuristic import DEFAULT_HEURISTIC
from gaitplan.plan.propagation import PhysicsPropagator
from gaitplan.plan.search import Progress, SearchOutcome

DEFAULT_TIME_LIMIT_S = 300.0  # planning, when neither the caller nor the scenario says


@dataclass(frozen=True)
class PlannerOptions:
    """Knobs every planner receives; each reads `time_limit_s`, `seed` and `progress`, and of
    the others the ones its `Planner.reads` names."""

    time_limit_s: float = DEFAULT_TIME_LIMIT_S
    max_expansions: int | None = None  # A*: non-time budget
    seed: int = 0
    progress: Progress | None = None
    heuristic_weight: float | None = None  # A*: f = g + w·h; None = the heuristic's default
    heuristic: str | None = None  # informed A*: grid | euclidean; None = the planner's own
    propagation: str = "physics"  # OMPL planners: physics | expected
    max_propagations: int | None = None  # OMPL planners: non-time budget, reproducible runs


# The optional knobs of `PlannerOptions`, each read by some planners only
OPTIONAL_OPTIONS = (
    "max_expansions",
    "heuristic_weight",
    "heuristic",
    "propagation",
    "max_propagations",
)
ASTAR_OPTIONS = frozenset({"max_expansions", "heuristic_weight", "heuristic"})
OMPL_OPTIONS = frozenset({"propagation", "max_propagations"})

PlanFn = Callable[[PhysicsPropagator, PlannerOptions], SearchOutcome]


@dataclass(frozen=True)
class Planner:
    name: str
    plan: PlanFn
    needs_expectations: bool  # only for control sets with expected transitions (a library)
    progress_unit: str  # what its `Progress` count counts
    summary: str  # one line for the CLI's help and the README
    reads: frozenset[str] = frozenset()  # the optional `PlannerOptions` knobs it uses
    # simulates several children of one parent (A*): its propagator runs the CPG of every
    # control at once on a parent's first child (`PhysicsPropagator.drive_every_control`)
    simulates_siblings: bool = False


PLANNERS: dict[str, Planner] = {}


def register_planner(planner: Planner) -> None:
    unknown = planner.reads - set(OPTIONAL_OPTIONS)
    if unknown:
        raise PlannerError(f"planner {planner.name!r} reads unknown options {sorted(unknown)}")
    PLANNERS[planner.name] = planner


def planner_help() -> str:
    """The registered planners as CLI help text: ``name (summary)``, comma separated."""
    return "; ".join(f"{p.name}: {p.summary}" for p in PLANNERS.values())


def get_planner(name: str) -> Planner:
    planner = PLANNERS.get(name)
    if planner is None:
        raise PlannerError(
            f"planner: unknown planner {name!r}; expected one of {', '.join(PLANNERS)}",
            parameter="planner",
        )
    return planner


def _astar(informed: bool, heuristic: str = DEFAULT_HEURISTIC, pairwise: bool = True) -> PlanFn:
    def plan(physics: PhysicsPropagator, options: PlannerOptions) -> SearchOutcome:
        return run_astar(
            physics,
            informed=informed,
            time_limit_s=options.time_limit_s,
            max_expansions=options.max_expansions,
            progress=options.progress,
            heuristic_weight=options.heuristic_weight,
            heuristic=options.heuristic or heuristic,
            pairwise=pairwise,
        )

    return plan


def _ompl(make_planner: Callable) -> PlanFn:
    """`make_planner(si, log, rng)` builds the OMPL planner for one run."""

    def plan(physics: PhysicsPropagator, options: PlannerOptions) -> SearchOutcome:
        from gaitplan.plan.ompl.run import run_ompl

        return run_ompl(
            make_planner,
            physics,
            propagation=options.propagation,
            time_limit_s=options.time_limit_s,
            max_propagations=options.max_propagations,
            seed=options.seed,
            progress=options.progress,
        )

    return plan


def _rrt(si, log, rng):
    from ompl import control as oc

    return oc.RRT(si)


def _kpiece(si, log, rng):
    from ompl import control as oc

    return oc.KPIECE1(si)


def _est(si, log, rng):
    from ompl import control as oc

    return oc.EST(si)


def _sst(si, log, rng):
    from gaitplan.plan.ompl.sst import SST

    return SST(si, log, rng)


def _register_astar(name: str, plan: PlanFn, needs_expectations: bool, summary: str) -> None:
    register_planner(
        Planner(
            name,
            plan,
            needs_expectations,
            "nodes expanded",
            summary,
            ASTAR_OPTIONS,
            simulates_siblings=True,
        )  # fmt: skip
    )


_register_astar("astar", _astar(True), True, "informed A* (default), grid heuristic")
# the informed A* before the grid heuristic, by name so a benchmark can run both
_register_astar(
    "astar-euclidean", _astar(True, "euclidean"), True, "informed A*, straight-line heuristic"
)
# ... and with steady expectations only (no switch table): the informed A* of library schema 1
_register_astar(
    "astar-euclidean-steady",
    _astar(True, "euclidean", False),
    True,
    "informed A*, straight line, no switch table",
)
_register_astar("astar-plain", _astar(False), False, "A* simulating every child")
for _name, _make, _summary in (
    ("rrt", _rrt, "OMPL's RRT"),
    ("kpiece", _kpiece, "OMPL's KPIECE1"),
    ("est", _est, "OMPL's EST"),
    ("sst", _sst, "Stable Sparse RRT"),
):
    register_planner(Planner(_name, _ompl(_make), False, "propagations", _summary, OMPL_OPTIONS))
