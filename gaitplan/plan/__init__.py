"""Planning with gait libraries: problem, validity, propagation, planners, execution, results."""

from __future__ import annotations

from gaitplan.plan.astar import DEFAULT_HEURISTIC_WEIGHT, GridSpec, run_astar
from gaitplan.plan.controls import Control, ControlSet, controls_from_library, random_control_set
from gaitplan.plan.drive import Drive
from gaitplan.plan.execute import Execution, execute_plan
from gaitplan.plan.planners import (
    PLANNERS,
    Planner,
    PlannerOptions,
    get_planner,
    register_planner,
)
from gaitplan.plan.problem import PlanningProblem, library_controls, load_problem
from gaitplan.plan.propagation import (
    PROPAGATIONS,
    Edge,
    ExpectedPropagator,
    PhysicsPropagator,
)
from gaitplan.plan.result import PlanResult
from gaitplan.plan.scenario import (
    Bounds,
    Cylinder,
    Goal,
    Scenario,
    load_scenario,
    scenario_from_dict,
)
from gaitplan.plan.search import Progress, SearchOutcome
from gaitplan.plan.solve import Solution, SolveRequest, solve
from gaitplan.plan.tree import Node, SearchTree
from gaitplan.plan.validity import ValidityChecker
from gaitplan.plan.world import PlanningWorld, SimState, world_mjcf

__all__ = [
    "DEFAULT_HEURISTIC_WEIGHT",
    "PLANNERS",
    "PROPAGATIONS",
    "Bounds",
    "Control",
    "ControlSet",
    "Cylinder",
    "Drive",
    "Edge",
    "Execution",
    "ExpectedPropagator",
    "Goal",
    "GridSpec",
    "Node",
    "PhysicsPropagator",
    "PlanResult",
    "Planner",
    "PlannerOptions",
    "PlanningProblem",
    "PlanningWorld",
    "Progress",
    "Scenario",
    "SearchOutcome",
    "SearchTree",
    "SimState",
    "Solution",
    "SolveRequest",
    "ValidityChecker",
    "controls_from_library",
    "execute_plan",
    "get_planner",
    "library_controls",
    "load_problem",
    "load_scenario",
    "random_control_set",
    "register_planner",
    "run_astar",
    "scenario_from_dict",
    "solve",
    "world_mjcf",
]
