"""The planners by name: informed A* (grid or euclidean heuristic) and plain A*, OMPL's RRT, KPIECE1 and EST, and SST.

A planner is a function of (physics propagator over a world, options) returning a
`SearchOutcome`; `register_planner` adds one. Each declares the optional knobs it reads
(`Planner.options`, `PlannerOption`s with type, help and range, as OMPL's planners carry a
ParamSet) and a one-line summary. From these declarations alone the solve request checks and
refuses a knob (a value out of range, or one its planner ignores), `api.solve` takes them as
keyword options and the CLI generates its ``--flags`` and help: a new option touches only the
planner that reads it. OMPL is imported only when an OMPL planner runs.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from types import MappingProxyType

from gaitplan import checks
from gaitplan.errors import InputError, PlannerError
from gaitplan.plan.astar import run_astar
from gaitplan.plan.heuristic import DEFAULT_HEURISTIC, DEFAULT_HEURISTIC_WEIGHTS, HEURISTICS
from gaitplan.plan.propagation import PROPAGATIONS, PhysicsPropagator
from gaitplan.plan.search import Progress, SearchOutcome

DEFAULT_TIME_LIMIT_S = 300.0  # planning, when neither the caller nor the scenario says


@dataclass(frozen=True)
class PlannerOption:
    """One optional knob a planner reads: its keyword (``heuristic_weight``, the CLI's
    ``--heuristic-weight``), value type (int, float or str), one line of help, the value the
    planner uses when it is not given (None: the planner decides), and its range: [low, high]
    for a number, `choices` for a string."""

    name: str
    kind: type
    help: str
    default: object = None
    low: float | None = None
    high: float | None = None
    choices: tuple[str, ...] = ()

    @property
    def flag(self) -> str:
        return "--" + self.name.replace("_", "-")

    def check(self, value: object) -> object:
        """`value` if it is of the option's type and in its range, else InputError naming it."""
        if self.kind is int:
            return checks.count(value, self.name, low=int(self.low), high=int(self.high))
        if self.kind is float:
            return checks.finite(value, self.name, low=self.low, high=self.high)
        return checks.one_of(value, self.name, self.choices)


@dataclass(frozen=True)
class Planner:
    name: str
    plan: PlanFn
    needs_expectations: bool  # only for control sets with expected transitions (a library)
    progress_unit: str  # what its `Progress` count counts
    summary: str  # one line for the CLI's help and the README
    options: tuple[PlannerOption, ...] = ()  # the optional knobs it reads
    # simulates several children of one parent (A*): its propagator runs the CPG of every
    # control at once on a parent's first child (`PhysicsPropagator.drive_every_control`)
    simulates_siblings: bool = False

    @property
    def reads(self) -> frozenset[str]:
        """The names of the optional knobs it reads."""
        return frozenset(o.name for o in self.options)


class PlannerOptions:
    """What a planner receives: the time limit (s), the seed, the progress callback — read by
    every planner — and the optional knobs given (`values`, by name; each read by the planners
    that declare it). `get(name)` is a knob's value, its declared default when not given."""

    def __init__(
        self,
        time_limit_s: float = DEFAULT_TIME_LIMIT_S,
        seed: int = 0,
        progress: Progress | None = None,
        **values: object,
    ):
        unknown = sorted(set(values) - set(OPTIONS))
        if unknown:
            raise PlannerError(
                f"unknown planner options {unknown}; expected some of {', '.join(OPTIONS)}"
            )
        self.time_limit_s = time_limit_s
        self.seed = seed
        self.progress = progress
        self.values: Mapping[str, object] = MappingProxyType(
            {k: v for k, v in values.items() if v is not None}
        )

    def get(self, name: str) -> object:
        return self.values[name] if name in self.values else OPTIONS[name].default

    def replace(self, **changes) -> PlannerOptions:
        """A copy with `changes` (``time_limit_s``, ``seed``, ``progress`` or knobs)."""
        fields = dict(time_limit_s=self.time_limit_s, seed=self.seed, progress=self.progress)
        return PlannerOptions(**{**fields, **self.values, **changes})

    def __eq__(self, other: object) -> bool:
        return isinstance(other, PlannerOptions) and (
            (self.time_limit_s, self.seed, self.progress, dict(self.values))
            == (other.time_limit_s, other.seed, other.progress, dict(other.values))
        )

    __hash__ = None

    def __repr__(self) -> str:
        knobs = "".join(f", {k}={v!r}" for k, v in self.values.items())
        return f"PlannerOptions(time_limit_s={self.time_limit_s!r}, seed={self.seed!r}{knobs})"


PlanFn = Callable[[PhysicsPropagator, PlannerOptions], SearchOutcome]

PLANNERS: dict[str, Planner] = {}
OPTIONS: dict[str, PlannerOption] = {}  # every registered planner's knobs, by name


def register_planner(planner: Planner) -> None:
    """Add `planner`; a knob another planner declares too must be declared the same."""
    for option in planner.options:
        known = OPTIONS.get(option.name)
        if known is not None and known != option:
            raise PlannerError(
                f"planner {planner.name!r} declares option {option.name!r} unlike the planners "
                f"that read it already ({', '.join(planners_reading(option.name))})"
            )
    for option in planner.options:
        OPTIONS.setdefault(option.name, option)
    PLANNERS[planner.name] = planner


def planners_reading(name: str) -> list[str]:
    """The registered planners that read knob `name`."""
    return [p.name for p in PLANNERS.values() if name in p.reads]


def planner_help() -> str:
    """The registered planners as CLI help text: ``name: summary``, semicolon separated."""
    return "; ".join(f"{p.name}: {p.summary}" for p in PLANNERS.values())


def option_help(option: PlannerOption) -> str:
    """A knob's CLI help: its line and the planners that read it."""
    return f"{option.help} (read by {', '.join(planners_reading(option.name))})"


def get_planner(name: str) -> Planner:
    planner = PLANNERS.get(name)
    if planner is None:
        raise PlannerError(
            f"planner: unknown planner {name!r}; expected one of {', '.join(PLANNERS)}",
            parameter="planner",
        )
    return planner


def check_knobs(given: Mapping[str, object]) -> dict[str, object]:
    """The knobs of `given` that are given (not None), each checked against its declaration:
    InputError naming it if no planner declares it or its value is out of range."""
    given = {k: v for k, v in given.items() if v is not None}
    unknown = sorted(set(given) - set(OPTIONS))
    if unknown:
        raise InputError(
            f"{unknown[0]}: not a planner option; expected one of {', '.join(OPTIONS)}",
            parameter=unknown[0],
        )
    return {key: OPTIONS[key].check(value) for key, value in given.items()}


def planner_knobs(name: str, given: Mapping[str, object]) -> dict[str, object]:
    """The knobs of `given` (None: not given) that planner `name` reads, checked
    (`check_knobs`); a knob it does not read is a PlannerError, unless it is the knob's
    default (it asks for nothing)."""
    planner = get_planner(name)
    given = check_knobs(given)
    for key, value in given.items():
        if key not in planner.reads and value != OPTIONS[key].default:
            raise PlannerError(
                f"{key}: planner {name} does not read it (it reads "
                f"{', '.join(sorted(planner.reads)) or 'no optional options'})",
                parameter=key,
            )
    return {k: v for k, v in given.items() if k in planner.reads}


# ---------------------------------------------------------------- the built-in planners

MAX_EXPANSIONS = PlannerOption(
    "max_expansions", int, "A*: stop after N node expansions (a budget that does not depend "
    "on the machine).", low=1, high=checks.MAX_BUDGET,
)  # fmt: skip
HEURISTIC = PlannerOption(
    "heuristic", str, f"Informed A*: {' (default) or '.join(HEURISTICS)}.", choices=HEURISTICS
)
HEURISTIC_WEIGHT = PlannerOption(
    "heuristic_weight", float, "A* f = g + w·h [default: "
    + ", ".join(f"{h} {w:.1f}" for h, w in DEFAULT_HEURISTIC_WEIGHTS.items()) + "].",
    low=1.0, high=100.0,
)  # fmt: skip
DURATIONS = ("all", "primitive")
SHORT_PRIMITIVES = PlannerOption(
    "durations", str, "A*: run each gait for every duration the library has (all: its short "
    "primitives too, a version-4 library) or for its primitive_duration_s only.",
    default=DURATIONS[0], choices=DURATIONS,
)  # fmt: skip
ASTAR_OPTIONS = (MAX_EXPANSIONS, HEURISTIC, HEURISTIC_WEIGHT, SHORT_PRIMITIVES)
PROPAGATION = PlannerOption(
    "propagation", str, f"OMPL planners: {' (default) or '.join(PROPAGATIONS)}.",
    default=PROPAGATIONS[0], choices=PROPAGATIONS,
)  # fmt: skip
MAX_PROPAGATIONS = PlannerOption(
    "max_propagations", int, "OMPL planners: stop after N propagations.",
    low=1, high=checks.MAX_BUDGET,
)  # fmt: skip
OMPL_OPTIONS = (PROPAGATION, MAX_PROPAGATIONS)
GOAL_BIAS = PlannerOption(
    "goal_bias", float, "RRT, SST: share of the samples drawn in the goal disc [default: 0.05, "
    "OMPL's].", low=0.0, high=1.0,
)  # fmt: skip


def _astar(informed: bool, heuristic: str = DEFAULT_HEURISTIC, pairwise: bool = True) -> PlanFn:
    def plan(physics: PhysicsPropagator, options: PlannerOptions) -> SearchOutcome:
        return run_astar(
            physics,
            informed=informed,
            time_limit_s=options.time_limit_s,
            max_expansions=options.get("max_expansions"),
            progress=options.progress,
            heuristic_weight=options.get("heuristic_weight"),
            heuristic=options.get("heuristic") or heuristic,
            pairwise=pairwise,
            short_primitives=options.get("durations") == "all",
        )

    return plan


def _ompl(make_planner: Callable) -> PlanFn:
    """`make_planner(si, log, rng, options)` builds the OMPL planner for one run."""

    def plan(physics: PhysicsPropagator, options: PlannerOptions) -> SearchOutcome:
        from gaitplan.plan.ompl.run import run_ompl

        return run_ompl(
            lambda si, log, rng: make_planner(si, log, rng, options),
            physics,
            propagation=options.get("propagation"),
            time_limit_s=options.time_limit_s,
            max_propagations=options.get("max_propagations"),
            seed=options.seed,
            progress=options.progress,
        )

    return plan


def _rrt(si, log, rng, options):
    from ompl import control as oc

    planner = oc.RRT(si)
    if options.get("goal_bias") is not None:
        planner.setGoalBias(options.get("goal_bias"))
    return planner


def _kpiece(si, log, rng, options):
    from ompl import control as oc

    return oc.KPIECE1(si)


def _est(si, log, rng, options):
    from ompl import control as oc

    return oc.EST(si)


def _sst(si, log, rng, options):
    from gaitplan.plan.ompl.sst import SST

    return SST(si, log, rng, goal_bias=options.get("goal_bias"))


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
for _name, _make, _summary, _options in (
    ("rrt", _rrt, "OMPL's RRT", (*OMPL_OPTIONS, GOAL_BIAS)),
    ("kpiece", _kpiece, "OMPL's KPIECE1", OMPL_OPTIONS),
    ("est", _est, "OMPL's EST", OMPL_OPTIONS),
    ("sst", _sst, "Stable Sparse RRT", (*OMPL_OPTIONS, GOAL_BIAS)),
):
    register_planner(Planner(_name, _ompl(_make), False, "propagations", _summary, _options))
