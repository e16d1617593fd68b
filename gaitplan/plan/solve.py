"""One planning request end to end: problem -> world -> planner -> execution(s) -> result.

A `SolveRequest` is the whole request, resolved once (defaults from the scenario, each planner
option checked against what the planner reads) by `SolveRequest.of`; `solve` carries it out: it
plans in the nominal model (among obstacles grown by the request's clearance), then executes with the request's executor once per disturbance draw
(draw k from ``SeedSequence([seed, k])``; the planner never sees a draw).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

from gaitplan.errors import PlannerError
from gaitplan.plan.controls import ControlSet
from gaitplan.plan.disturbance import Disturbance, DisturbanceDraw, draw_disturbance
from gaitplan.plan.execute import Execution
from gaitplan.plan.executors import PlannedRun, get_executor, run_executor
from gaitplan.plan.planners import DEFAULT_TIME_LIMIT_S, PlannerOptions, get_planner, planner_knobs
from gaitplan.plan.problem import PlanningProblem
from gaitplan.plan.propagation import ExpectedPropagator, PhysicsPropagator
from gaitplan.plan.result import PlanResult
from gaitplan.plan.search import Progress
from gaitplan.plan.tree import Node, SearchTree
from gaitplan.plan.world import PlanningWorld

# fractions of the requested clearance tried in turn until the planner finds a plan
CLEARANCE_FALLBACKS = (1.0, 0.5, 0.0)


@dataclass(frozen=True)
class SolveRequest:
    """What to plan with and how to execute: the planner by name, its options, the executor by
    name, the disturbance of the execution world (None: the nominal model) and the number of
    draws to execute."""

    planner: str
    options: PlannerOptions
    executor: str = "open-loop"
    disturbance: Disturbance | None = None
    draws: int = 1
    # the planner keeps this far from the obstacles (grown by it); when no plan does, half of
    # it, then none (`CLEARANCE_FALLBACKS`; the result says which it kept)
    clearance_m: float = 0.0
    adapt: str = "none"  # the executor's online correction of the expectations

    @classmethod
    def of(
        cls,
        problem: PlanningProblem,
        *,
        planner: str | None = None,
        time_limit_s: float | None = None,
        seed: int | None = None,
        executor: str = "open-loop",
        disturbance: Disturbance | None = None,
        draws: int = 1,
        clearance_m: float = 0.0,
        adapt: str = "none",
        **planner_options,
    ) -> SolveRequest:
        """The request for `problem`: unset planner, time limit and seed from the scenario
        (else informed A*, `DEFAULT_TIME_LIMIT_S`, 0); `planner_options` are knobs the planners
        declare (`Planner.options`; None: unset), checked by `planner_knobs`: refused out of
        range or when the planner does not read them."""
        scenario = problem.scenario
        name = problem.default_planner if planner is None else planner
        kind = get_executor(executor)
        knobs = planner_knobs(name, planner_options)
        if not kind.runs_short_primitives and "durations" in get_planner(name).reads:
            if knobs.get("durations") == "all" and problem.controls.short_durations_s:
                raise PlannerError(
                    f"durations: executor {executor} decides once per primitive of "
                    f"{problem.controls.duration_s:g} s and cannot run short primitives; "
                    "plan with durations primitive or execute open-loop",
                    parameter="durations",
                )
            knobs["durations"] = "primitive"
        options = PlannerOptions(
            time_limit_s=time_limit_s or scenario.time_limit_s or DEFAULT_TIME_LIMIT_S,
            seed=scenario.seed if seed is None else seed,
            **knobs,
        )
        if disturbance is not None and disturbance.is_nominal:
            disturbance = None
        return cls(name, options, executor, disturbance, draws, clearance_m, adapt)


@dataclass
class Solution:
    """A result plus what the recording needs (tree, world, controls)."""

    result: PlanResult
    tree: SearchTree
    world: PlanningWorld
    controls: ControlSet
    goal_node: Node | None = None  # the tree node the plan ends at


def solve(
    problem: PlanningProblem, request: SolveRequest, progress: Progress | None = None
) -> Solution:
    """Plan `problem` as `request` says in the nominal model, then execute the plan (or the
    executor's policy) in MuJoCo once per draw: the ground truth."""
    chosen = get_planner(request.planner)
    options = request.options.replace(progress=progress)
    wall = 0.0
    propagations = 0
    sim_time_s = 0.0
    for fraction in CLEARANCE_FALLBACKS:
        clearance_m = request.clearance_m * fraction
        world = PlanningWorld(problem.with_clearance(clearance_m), seed=options.seed)
        physics = PhysicsPropagator(world, drive_every_control=chosen.simulates_siblings)
        t0 = time.perf_counter()
        outcome = chosen.plan(physics, options)
        wall += time.perf_counter() - t0
        propagations += physics.n_propagations
        sim_time_s += physics.sim_time_s
        if outcome.goal_node is not None or clearance_m == 0:
            break
    controls = problem.controls
    chain = [] if outcome.goal_node is None else outcome.tree.lineage(outcome.goal_node)
    plan = tuple((n.control, n.duration_s) for n in chain[1:])
    waypoints = tuple(tuple(float(v) for v in n.pose.as_array()) for n in chain)
    executions = _execute(world, chain, request, chosen, problem.scenario, clearance_m)
    result = PlanResult(
        scenario=problem.scenario.name,
        status=outcome.status,
        planner=request.planner,
        control_set=controls.name,
        nodes_expanded=outcome.nodes_expanded,
        physics_propagations=propagations,
        sim_time_s=sim_time_s,
        wall_time_s=wall,
        plan=plan,
        waypoints=waypoints,
        executed=executions[0] if executions else None,
        world_mismatch=problem.world_mismatch,
        executions=tuple(executions),
        executor=request.executor,
        disturbance=None if request.disturbance is None else request.disturbance.name,
        obstacle_contacts=world.obstacle_contacts,
        clearance_m=clearance_m,
        requested_clearance_m=request.clearance_m,
    )
    return Solution(result, outcome.tree, world, controls, outcome.goal_node)


def _execute(
    world: PlanningWorld,
    chain: list[Node],
    request: SolveRequest,
    planner,
    scenario,
    clearance_m: float,
) -> list[Execution]:
    kind = get_executor(request.executor)
    if kind.needs_plan and not chain:
        return []
    options = request.options

    def replan(start: PlanningWorld, budget_s: float, motion=None) -> list[Node] | None:
        """A plan from `start` within `budget_s`: over the library's expectations (or the
        executor's corrected ones, `motion`) where it has them (the executor checks each gait
        in physics before it runs it), else simulated."""
        search = (
            ExpectedPropagator(start.problem, start, motion)
            if start.problem.controls.has_expectations
            else PhysicsPropagator(start, drive_every_control=planner.simulates_siblings)
        )
        again = planner.plan(search, options.replace(time_limit_s=budget_s, progress=None))
        return None if again.goal_node is None else again.tree.lineage(again.goal_node)

    prepared = kind.prepare(PlannedRun(world, chain, replan, request.adapt, scenario, clearance_m))
    return [
        run_executor(request.executor, prepared, world, draw, scenario)
        for draw in _draws(world, request)
    ]


def _draws(world: PlanningWorld, request: SolveRequest) -> list[DisturbanceDraw | None]:
    if request.disturbance is None:
        return [None] * request.draws
    n_actuators, n_bodies = len(world.spec.actuators), world.model.nbody
    return [
        draw_disturbance(request.disturbance, request.options.seed, k, n_actuators, n_bodies)
        for k in range(request.draws)
    ]
