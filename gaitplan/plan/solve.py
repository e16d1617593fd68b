"""One planning problem end to end: scenario -> world -> planner -> execution -> result."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from gaitplan.errors import GaitplanError, PlannerError, ScenarioError
from gaitplan.library import load_library
from gaitplan.plan.astar import Progress, SearchOutcome, run_astar
from gaitplan.plan.controls import ControlSet, controls_from_library
from gaitplan.plan.execute import execute_plan
from gaitplan.plan.ompl_planners import OMPL_PLANNERS, run_ompl
from gaitplan.plan.result import PlanResult
from gaitplan.plan.scenario import Scenario
from gaitplan.plan.tree import Node, SearchTree
from gaitplan.plan.world import PlanningWorld
from gaitplan.robots import get_robot

DEFAULT_TIME_LIMIT_S = 300.0
# Weighted A*: f = g + 1.5 h. Expected transitions are steady-state averages and so optimistic
# right after a gait switch; with weight 1 the informed search validates nearly every sibling
# before expanding (free goal3: 199 expansions/571 propagations at 1.0, 14/32 at 1.5, same plan
# length; all 16 goals: tools/results/astar-weight/). 1.0 restores f = g + h.
DEFAULT_HEURISTIC_WEIGHT = 1.5


@dataclass
class Solution:
    """A result plus what the recording needs (tree, world, controls)."""

    result: PlanResult
    tree: SearchTree
    world: PlanningWorld
    controls: ControlSet
    goal_node: Node | None = None  # the tree node the plan ends at


def library_controls(scenario: Scenario, library_path: str | Path | None) -> ControlSet:
    path = Path(library_path) if library_path is not None else scenario.library_path
    if path is None:
        raise ScenarioError(
            f"{scenario.source}: library is missing (give it in the file or --library)"
        )
    spec = get_robot(scenario.robot)
    try:
        library = load_library(path, spec)
    except GaitplanError as exc:
        raise ScenarioError(f"{scenario.source}: library: {exc}") from None
    if not library.gaits:
        raise ScenarioError(f"{scenario.source}: library {path} holds no gaits")
    return controls_from_library(library, name=path.stem)


@dataclass(frozen=True)
class PlannerOptions:
    """Knobs every planner receives; each uses the ones that apply to it."""

    time_limit_s: float = DEFAULT_TIME_LIMIT_S
    max_expansions: int | None = None
    seed: int = 0
    progress: Progress | None = None
    heuristic_weight: float = DEFAULT_HEURISTIC_WEIGHT
    propagation: str = "physics"  # OMPL planners: physics | expected
    max_propagations: int | None = None  # OMPL planners: non-time budget, reproducible runs


PlannerFn = Callable[[PlanningWorld, ControlSet, PlannerOptions], SearchOutcome]


def _astar(informed: bool) -> PlannerFn:
    def plan(world: PlanningWorld, controls: ControlSet, options: PlannerOptions) -> SearchOutcome:
        return run_astar(
            world,
            controls,
            informed=informed,
            time_limit_s=options.time_limit_s,
            max_expansions=options.max_expansions,
            progress=options.progress,
            heuristic_weight=options.heuristic_weight,
        )

    return plan


def _ompl(name: str) -> PlannerFn:
    def plan(world: PlanningWorld, controls: ControlSet, options: PlannerOptions) -> SearchOutcome:
        return run_ompl(
            name,
            world,
            controls,
            propagation=options.propagation,
            time_limit_s=options.time_limit_s,
            max_propagations=options.max_propagations,
            seed=options.seed,
            progress=options.progress,
        )

    return plan


PLANNERS: dict[str, PlannerFn] = {
    "astar": _astar(True),
    "astar-plain": _astar(False),
    **{name: _ompl(name) for name in OMPL_PLANNERS},
}


def solve(
    scenario: Scenario,
    controls: ControlSet,
    planner: str = "astar",
    time_limit_s: float | None = None,
    seed: int | None = None,
    progress: Progress | None = None,
    max_expansions: int | None = None,
    heuristic_weight: float | None = None,
    propagation: str = "physics",
    max_propagations: int | None = None,
) -> Solution:
    """Plan with `planner`, then execute the plan open-loop in MuJoCo (the ground truth)."""
    if planner not in PLANNERS:
        raise PlannerError(
            f"--planner: unknown planner {planner!r}; expected one of {', '.join(PLANNERS)}"
        )
    options = PlannerOptions(
        time_limit_s=time_limit_s or scenario.time_limit_s or DEFAULT_TIME_LIMIT_S,
        max_expansions=max_expansions,
        seed=scenario.seed if seed is None else seed,
        progress=progress,
        heuristic_weight=DEFAULT_HEURISTIC_WEIGHT if heuristic_weight is None else heuristic_weight,
        propagation=propagation,
        max_propagations=max_propagations,
    )
    spec = get_robot(scenario.robot)
    world = PlanningWorld(spec, scenario, seed=options.seed, drive=controls.drive)
    t0 = time.perf_counter()
    outcome = PLANNERS[planner](world, controls, options)
    wall = time.perf_counter() - t0
    plan, waypoints, executed = (), (), None
    if outcome.goal_node is not None:
        chain = outcome.tree.lineage(outcome.goal_node)
        plan = tuple((n.control, controls.duration_s) for n in chain[1:])
        waypoints = tuple(tuple(float(v) for v in n.pose.as_array()) for n in chain)
        executed = execute_plan(world, controls, list(plan))
    result = PlanResult(
        scenario=scenario.name,
        status=outcome.status,
        planner=planner,
        control_set=controls.name,
        nodes_expanded=outcome.nodes_expanded,
        physics_propagations=world.physics_propagations,
        sim_time_s=world.sim_time_s,
        wall_time_s=wall,
        plan=plan,
        waypoints=waypoints,
        executed=executed,
    )
    return Solution(result, outcome.tree, world, controls, outcome.goal_node)
