"""One planning problem end to end: problem -> world -> planner -> execution -> result."""

from __future__ import annotations

import time
from dataclasses import dataclass

from gaitplan.plan.controls import ControlSet
from gaitplan.plan.execute import execute_plan
from gaitplan.plan.planners import DEFAULT_TIME_LIMIT_S, PlannerOptions, get_planner
from gaitplan.plan.problem import PlanningProblem
from gaitplan.plan.propagation import PhysicsPropagator
from gaitplan.plan.result import PlanResult
from gaitplan.plan.scenario import Scenario
from gaitplan.plan.search import Progress
from gaitplan.plan.tree import Node, SearchTree
from gaitplan.plan.world import PlanningWorld


@dataclass
class Solution:
    """A result plus what the recording needs (tree, world, controls)."""

    result: PlanResult
    tree: SearchTree
    world: PlanningWorld
    controls: ControlSet
    goal_node: Node | None = None  # the tree node the plan ends at


def solve(
    scenario: Scenario,
    controls: ControlSet,
    planner: str | None = None,
    time_limit_s: float | None = None,
    seed: int | None = None,
    progress: Progress | None = None,
    max_expansions: int | None = None,
    heuristic_weight: float | None = None,
    propagation: str = "physics",
    max_propagations: int | None = None,
    heuristic: str | None = None,
) -> Solution:
    """Plan with `planner` (default: the scenario's, else astar), then execute the plan
    open-loop in MuJoCo (the ground truth). Unset limits and seed come from the scenario.
    `heuristic` (informed A*: grid | euclidean) defaults to the planner's own.

    `load_problem` resolves a scenario file and its control set for this call.
    """
    problem = PlanningProblem.of(scenario, controls)
    name = planner or problem.default_planner
    chosen = get_planner(name)
    options = PlannerOptions(
        time_limit_s=time_limit_s or scenario.time_limit_s or DEFAULT_TIME_LIMIT_S,
        max_expansions=max_expansions,
        seed=scenario.seed if seed is None else seed,
        progress=progress,
        heuristic_weight=heuristic_weight,
        propagation=propagation,
        max_propagations=max_propagations,
        heuristic=heuristic,
    )
    world = PlanningWorld(problem, seed=options.seed)
    physics = PhysicsPropagator(world, drive_every_control=chosen.simulates_siblings)
    t0 = time.perf_counter()
    outcome = chosen.plan(physics, options)
    wall = time.perf_counter() - t0
    plan, waypoints, executed = (), (), None
    if outcome.goal_node is not None:
        chain = outcome.tree.lineage(outcome.goal_node)
        plan = tuple((n.control, controls.duration_s) for n in chain[1:])
        waypoints = tuple(tuple(float(v) for v in n.pose.as_array()) for n in chain)
        executed = execute_plan(world, list(plan))
    result = PlanResult(
        scenario=scenario.name,
        status=outcome.status,
        planner=name,
        control_set=controls.name,
        nodes_expanded=outcome.nodes_expanded,
        physics_propagations=physics.n_propagations,
        sim_time_s=physics.sim_time_s,
        wall_time_s=wall,
        plan=plan,
        waypoints=waypoints,
        executed=executed,
        obstacle_contacts=world.obstacle_contacts,
    )
    return Solution(result, outcome.tree, world, controls, outcome.goal_node)
