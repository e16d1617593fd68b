"""Planning with gait libraries: scenarios, physics edges, A*, OMPL planners, open-loop execution."""

from __future__ import annotations

from gaitplan.plan.astar import GridSpec, SearchOutcome, run_astar
from gaitplan.plan.controls import Control, ControlSet, controls_from_library
from gaitplan.plan.execute import Execution, execute_plan
from gaitplan.plan.ompl_planners import OMPL_PLANNERS, PROPAGATIONS, gait_index, run_ompl
from gaitplan.plan.result import PlanResult
from gaitplan.plan.scenario import (
    Bounds,
    Cylinder,
    Goal,
    Scenario,
    load_scenario,
    scenario_from_dict,
)
from gaitplan.plan.solve import PLANNERS, PlannerOptions, Solution, library_controls, solve
from gaitplan.plan.tree import Node, SearchTree
from gaitplan.plan.world import Edge, PlanningWorld, SimState, world_mjcf

__all__ = [
    "OMPL_PLANNERS",
    "PLANNERS",
    "PROPAGATIONS",
    "Bounds",
    "Control",
    "ControlSet",
    "Cylinder",
    "Edge",
    "Execution",
    "Goal",
    "GridSpec",
    "Node",
    "PlanResult",
    "PlannerOptions",
    "PlanningWorld",
    "Scenario",
    "SearchOutcome",
    "SearchTree",
    "SimState",
    "Solution",
    "controls_from_library",
    "execute_plan",
    "gait_index",
    "library_controls",
    "load_scenario",
    "run_astar",
    "run_ompl",
    "scenario_from_dict",
    "solve",
    "world_mjcf",
]
