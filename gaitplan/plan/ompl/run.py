"""One OMPL planner run: log, setup, goal, planner, solve, tree.

Stops at the first exact solution (rrt, kpiece, est) or at the time limit / propagation budget
(sst, which keeps improving its best path until then). With `max_propagations` and a generous
time limit the run is a pure function of (scenario, library, seed, budget) for sst always and for
the others in the first OMPL solve of a process (see `seed_ompl`).
"""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np
from ompl import base as ob
from ompl import util as ou

from gaitplan.plan.ompl.goal import GoalDisc
from gaitplan.plan.ompl.result import search_outcome
from gaitplan.plan.ompl.space import make_setup, seed_ompl, state_key
from gaitplan.plan.propagation import PhysicsPropagator, make_propagator
from gaitplan.plan.propagation_log import PropagationLog
from gaitplan.plan.search import Progress, SearchOutcome

# (space information, log, numpy Generator from the seed) -> an OMPL planner
MakePlanner = Callable[[object, PropagationLog, np.random.Generator], ob.Planner]


def run_ompl(
    make_planner: MakePlanner,
    physics: PhysicsPropagator,
    *,
    propagation: str = "physics",
    time_limit_s: float,
    max_propagations: int | None = None,
    seed: int = 0,
    progress: Progress | None = None,
) -> SearchOutcome:
    """Plan from the world's start with edges from `propagation` (physics: through `physics`)."""
    world = physics.world
    log = PropagationLog(
        world.problem,
        make_propagator(propagation, physics),
        world.start_pose,
        world.start_state,
        progress,
    )
    t0 = time.perf_counter()
    if log.records[0].reached_goal:
        return search_outcome("solved", log, [0], 0, t0)

    ou.setLogLevel(ou.LOG_ERROR)
    seed_ompl(seed)
    ss, _space = make_setup(log)
    si = ss.getSpaceInformation()
    ss.setGoal(GoalDisc(si, log, np.random.default_rng(seed)))
    planner = make_planner(si, log, np.random.default_rng(seed))
    ss.setPlanner(planner)

    def stop() -> bool:
        return time.perf_counter() - t0 > time_limit_s or (
            max_propagations is not None and log.n_propagations >= max_propagations
        )

    ss.solve(ob.PlannerTerminationCondition(stop))
    tree_keys = _tree_keys(ss, si, planner)
    path = [state_key(s) for s in ss.getSolutionPath().getStates()] if ss.haveSolutionPath() else []
    solved = ss.haveExactSolutionPath() and bool(path) and log.records[path[-1]].reached_goal
    status = "solved" if solved else "timeout"
    return search_outcome(status, log, tree_keys, path[-1] if solved else None, t0)


def _tree_keys(ss, si, planner) -> list[int]:
    """Keys of the tree's vertices: a Python planner lists them itself (`tree_keys`, since
    overriding `getPlannerData` aborts the wheel); the C++ ones through PlannerData."""
    if hasattr(planner, "tree_keys"):
        return planner.tree_keys()
    data = ob.PlannerData(si)
    ss.getPlannerData(data)
    return [state_key(data.getVertex(i).getState()) for i in range(data.numVertices())]
