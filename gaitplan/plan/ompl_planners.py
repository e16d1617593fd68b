"""OMPL control-space planners (RRT, KPIECE1, EST, and SST in Python) over a gait library.

The OMPL problem: state = compound of SE(2) (the scenario's bounds) and a 1-D real "key"
(subspace weight 0, so it never enters distances); control = a 1-D real on [-0.5, N-0.5]
rounded to a gait index (the 2.0.1 wheel has no DiscreteControlSpace binding); each control is
applied for exactly one primitive duration (propagation step = primitive, min = max = 1 step),
so every tree edge is one gait primitive, like the A*'s edges.

OMPL states cannot hold Python objects, so the key is an index into an `EdgeTable` kept by the
planner run: every propagation appends a record (parent key, gait, pose, full `SimState`,
simulated path, validity, reached-goal), and writes the new record's key into the result
state. Keys grow by one per propagation, so they are also the creation order of tree vertices
(PlannerData's vertex order is not). A propagation from key k restores record k's full MuJoCo +
CPG state (`physics`) or composes the gait's expected SE(2) transition onto record k's pose
(`expected`). The validity checker rejects a state whose record's edge collided, tipped, left
the bounds or diverged, and any pose whose footprint disc touches a cylinder or the bounds;
the goal region counts a state whose edge passed through the goal disc as satisfied.

OMPL objects are created only inside `run_ompl` and no callback holds one (a callback closing
over `si` makes a reference cycle nanobind reports as leaks at exit).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from gaitplan.errors import PlannerError
from gaitplan.geometry import SE2, arc_points
from gaitplan.plan.astar import Progress, SearchOutcome
from gaitplan.plan.controls import ControlSet
from gaitplan.plan.tree import Node, SearchTree
from gaitplan.plan.world import PlanningWorld, SimState

PROPAGATIONS = ("physics", "expected")
OMPL_PLANNERS = ("rrt", "kpiece", "est", "sst")
KEY_MAX = 1e9  # bounds of the key subspace; far above any reachable propagation count
GOAL_THRESHOLD = 1e-9  # distanceGoal is exactly 0 inside the disc; threshold 0 never satisfies


def gait_index(u: float, n_gaits: int) -> int:
    """Round a real control on [-0.5, n-0.5] to the nearest gait index in 0..n-1 (halves up)."""
    return min(n_gaits - 1, max(0, int(math.floor(u + 0.5))))


@dataclass
class EdgeRecord:
    """One propagation: the edge parent -> this key, whatever its outcome."""

    key: int
    parent: int | None
    gait: int | None
    g_s: float
    pose: SE2
    state: SimState | None  # full simulator + CPG state at the end (physics only)
    path_xy_m: np.ndarray | None  # (n, 2) simulated path, or the expected arc
    valid: bool = True
    reason: str | None = None
    reached_goal: bool = False


@dataclass
class EdgeTable:
    """Snapshot table behind the OMPL keys, and the one place that propagates edges."""

    world: PlanningWorld
    controls: ControlSet
    propagation: str
    records: list[EdgeRecord] = field(default_factory=list)
    best_distance_m: float = math.inf
    progress: Progress | None = None

    def __post_init__(self) -> None:
        if self.propagation not in PROPAGATIONS:
            raise PlannerError(
                f"--propagation: unknown propagation {self.propagation!r}; "
                f"expected one of {', '.join(PROPAGATIONS)}"
            )
        if self.propagation == "expected" and not self.controls.has_expectations:
            raise PlannerError(
                f"expected propagation needs expected transitions; control set "
                f"{self.controls.name!r} has none (use --propagation physics)"
            )
        world = self.world
        start = world.start_pose
        self.records.append(
            EdgeRecord(0, None, None, 0.0, start, world.start_state, None, True, None, False)
        )
        self.best_distance_m = world.scenario.goal.distance_m(start.x, start.y)
        self.records[0].reached_goal = world.scenario.goal.contains(start.x, start.y)

    @property
    def n_propagations(self) -> int:
        return len(self.records) - 1

    def pose_is_free(self, pose: SE2) -> bool:
        """Footprint disc inside the bounds and clear of every cylinder."""
        r = self.world.spec.footprint_radius_m
        sc = self.world.scenario
        return sc.bounds.contains(pose.x, pose.y, margin_m=r) and all(
            c.clearance_m(pose.x, pose.y) >= r for c in sc.obstacles
        )

    def propagate(self, parent_key: int, gait: int) -> EdgeRecord:
        """Apply `gait` for one primitive from record `parent_key`; append and return the record."""
        parent = self.records[parent_key]
        control = self.controls.controls[gait]
        duration = self.controls.duration_s
        key = len(self.records)
        goal = self.world.scenario.goal
        if self.propagation == "physics":
            edge = self.world.simulate(parent.state, control.params, duration)
            rec = EdgeRecord(
                key,
                parent_key,
                gait,
                parent.g_s + duration,
                edge.end_pose,
                edge.end_state,
                edge.path_xy_m,
                edge.valid,
                edge.reason,
                edge.reached_goal,
            )
        else:
            pose = parent.pose.compose(control.expected_delta)
            arc = arc_points(parent.pose, control.expected_delta)
            free = all(self.pose_is_free(SE2(x, y, 0.0)) for x, y in arc)
            reached = free and any(goal.contains(x, y) for x, y in arc)
            reason = None if free else "collision"
            rec = EdgeRecord(
                key, parent_key, gait, parent.g_s + duration, pose, None, arc, free, reason, reached
            )
        self.records.append(rec)
        if rec.valid:
            self.best_distance_m = min(
                self.best_distance_m, goal.distance_m(rec.pose.x, rec.pose.y)
            )
        if self.progress is not None:
            self.progress(self.n_propagations, self.best_distance_m)
        return rec

    def record_of(self, state) -> EdgeRecord | None:
        """The record an OMPL compound state points to (None for sampled, never-propagated states)."""
        key = int(round(state[1][0]))
        return self.records[key] if 0 <= key < len(self.records) else None

    def state_is_valid(self, state) -> bool:
        rec = self.record_of(state)
        if rec is not None and not rec.valid:
            return False
        return self.pose_is_free(SE2(state[0].getX(), state[0].getY(), state[0].getYaw()))


def write_state(state, pose: SE2, key: int) -> None:
    state[0].setX(pose.x)
    state[0].setY(pose.y)
    state[0].setYaw(pose.theta)
    state[1][0] = float(key)


def state_key(state) -> int:
    return int(round(state[1][0]))


_OMPL_SEEDED: list[int] = []  # OMPL's seed is process-global and can be set only once


def _seed_ompl(ou, seed: int) -> None:
    """Seed OMPL's global RNG before it first generates a seed; later calls cannot reseed it.

    So the first OMPL solve in a process (every `gaitplan solve`) is reproducible from `seed`;
    further solves in the same process draw on the continuing OMPL seed sequence (sst excepted:
    it samples with its own numpy Generator from `seed`).
    """
    if not _OMPL_SEEDED:
        ou.RNG.setSeed(int(seed) + 1)  # OMPL refuses seed 0
        _OMPL_SEEDED.append(int(seed))


def run_ompl(
    planner_name: str,
    world: PlanningWorld,
    controls: ControlSet,
    *,
    propagation: str = "physics",
    time_limit_s: float = 300.0,
    max_propagations: int | None = None,
    seed: int = 0,
    progress: Progress | None = None,
) -> SearchOutcome:
    """Plan with one of OMPL_PLANNERS; the OMPL tree comes back as a `SearchTree`.

    Stops at the first exact solution (rrt, kpiece, est) or at the time limit / propagation
    budget (sst, which keeps improving its best path until then). With `max_propagations` and a
    generous time limit the run is a pure function of (scenario, library, seed, budget) for sst
    always and for the others in the first OMPL solve of a process (see `_seed_ompl`).
    """
    from ompl import base as ob
    from ompl import control as oc
    from ompl import util as ou

    from gaitplan.plan.sst import SST

    if planner_name not in OMPL_PLANNERS:
        raise PlannerError(
            f"unknown OMPL planner {planner_name!r}; expected one of {OMPL_PLANNERS}"
        )
    table = EdgeTable(world, controls, propagation, progress=progress)
    t0 = time.perf_counter()
    if table.records[0].reached_goal:
        return _outcome("solved", table, [0], 0, t0)

    ou.setLogLevel(ou.LOG_ERROR)
    _seed_ompl(ou, seed)
    space = ob.CompoundStateSpace()
    se2 = ob.SE2StateSpace()
    bounds = world.scenario.bounds
    xy = ob.RealVectorBounds(2)
    xy.setLow(0, bounds.xmin)
    xy.setHigh(0, bounds.xmax)
    xy.setLow(1, bounds.ymin)
    xy.setHigh(1, bounds.ymax)
    se2.setBounds(xy)
    keys = ob.RealVectorStateSpace(1)
    kb = ob.RealVectorBounds(1)
    kb.setLow(0.0)
    kb.setHigh(KEY_MAX)
    keys.setBounds(kb)
    space.addSubspace(se2, 1.0)
    space.addSubspace(keys, 0.0)
    space.registerDefaultProjection(ob.SubspaceProjectionEvaluator(space, 0))  # KPIECE1, EST
    cspace = oc.RealVectorControlSpace(space, 1)
    cb = ob.RealVectorBounds(1)
    cb.setLow(-0.5)
    cb.setHigh(len(controls) - 0.5)
    cspace.setBounds(cb)
    ss = oc.SimpleSetup(cspace)
    si = ss.getSpaceInformation()
    n_gaits = len(controls)

    def propagate(start, control, duration_s, result) -> None:
        rec = table.propagate(state_key(start), gait_index(control[0], n_gaits))
        write_state(result, rec.pose, rec.key)

    def goal_distance(state) -> float:
        rec = table.record_of(state)
        if rec is not None and rec.reached_goal:
            return 0.0
        return world.scenario.goal.distance_m(state[0].getX(), state[0].getY())

    goal_rng = np.random.default_rng(seed)

    def sample_goal(state) -> None:
        disc = world.scenario.goal
        r, a = disc.radius_m * math.sqrt(goal_rng.random()), goal_rng.uniform(-math.pi, math.pi)
        pose = SE2(
            disc.x + r * math.cos(a), disc.y + r * math.sin(a), goal_rng.uniform(-math.pi, math.pi)
        )
        write_state(state, pose, int(KEY_MAX))  # a key no record has

    class GoalDisc(ob.GoalSampleableRegion):
        """The goal disc; sampleable, so RRT's goal bias steers toward it."""

        def __init__(self, si_) -> None:
            super().__init__(si_)
            self.setThreshold(GOAL_THRESHOLD)

        def distanceGoal(self, state) -> float:
            return goal_distance(state)

        def sampleGoal(self, state) -> None:
            sample_goal(state)

        def maxSampleCount(self) -> int:
            return 1 << 30

    ss.setStatePropagator(propagate)
    ss.setStateValidityChecker(table.state_is_valid)
    si.setPropagationStepSize(controls.duration_s)
    si.setMinMaxControlDuration(1, 1)
    start = space.allocState()
    write_state(start, world.start_pose, 0)
    ss.setStartState(start)
    ss.setGoal(GoalDisc(si))
    if planner_name == "rrt":
        planner = oc.RRT(si)
    elif planner_name == "kpiece":
        planner = oc.KPIECE1(si)
    elif planner_name == "est":
        planner = oc.EST(si)
    else:
        planner = SST(si, table, np.random.default_rng(seed))
    ss.setPlanner(planner)

    def stop() -> bool:
        return time.perf_counter() - t0 > time_limit_s or (
            max_propagations is not None and table.n_propagations >= max_propagations
        )

    ss.solve(ob.PlannerTerminationCondition(stop))
    if planner_name == "sst":
        tree_keys = planner.tree_keys()
    else:
        data = ob.PlannerData(si)
        ss.getPlannerData(data)
        tree_keys = [state_key(data.getVertex(i).getState()) for i in range(data.numVertices())]
    path = [state_key(s) for s in ss.getSolutionPath().getStates()] if ss.haveSolutionPath() else []
    solved = ss.haveExactSolutionPath() and bool(path) and table.records[path[-1]].reached_goal
    status = "solved" if solved else "timeout"
    return _outcome(status, table, tree_keys, path[-1] if solved else None, t0)


def _outcome(
    status: str, table: EdgeTable, tree_keys, goal_key: int | None, t0: float
) -> SearchOutcome:
    tree, node_of = tree_from_records(table, tree_keys)
    goal_node = node_of.get(goal_key) if goal_key is not None else None
    n_vertices = sum(1 for n in tree.nodes if n.expansion_index is not None)
    return SearchOutcome(status, tree, goal_node, n_vertices, time.perf_counter() - t0)


def tree_from_records(table: EdgeTable, tree_keys) -> tuple[SearchTree, dict[int, Node]]:
    """The OMPL tree as a `SearchTree`: vertices in creation (key) order, each with its
    `expansion_index`, then the rejected propagations out of those vertices (no index)."""
    goal = table.world.scenario.goal
    speed = table.controls.top_speed_m_s
    tree = SearchTree()
    node_of: dict[int, Node] = {}
    for key in sorted(set(int(k) for k in tree_keys) | {0}):
        rec = table.records[key]
        if rec.parent is not None and rec.parent not in node_of:
            continue  # cannot happen with one-primitive edges: a vertex's parent is a vertex
        node = tree.add(
            parent=None if rec.parent is None else node_of[rec.parent].id,
            control=rec.gait,
            g_s=rec.g_s,
            pose=rec.pose,
            f_s=rec.g_s + goal.distance_m(rec.pose.x, rec.pose.y) / speed,
            state=rec.state,
            path_xy_m=rec.path_xy_m,
            expansion_index=len(node_of),
            reached_goal=rec.reached_goal,
        )
        node_of[key] = node
    for rec in table.records:
        if not rec.valid and rec.parent in node_of:
            tree.add(
                parent=node_of[rec.parent].id,
                control=rec.gait,
                g_s=rec.g_s,
                pose=rec.pose,
                path_xy_m=rec.path_xy_m,
                invalid_reason=rec.reason,
            )
    return tree, node_of
