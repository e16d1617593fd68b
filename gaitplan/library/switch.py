"""Gait-switch transitions: what gait j's first primitive does right after gait i ran steadily.

A library's steady expectation (`Gait.transition`) averages windows of a gait that has run for
`settle_duration_s`; the planner applies it after *any* gait, which is wrong right after a
switch. The switch table measures every ordered pair (i → j, i ≠ j) in the same simulator
(`RobotSimulator` in the library's world) and with the evaluator's start policy (`n_starts` CPG
starts with perturbed phases, here from ``SeedSequence([seed, bin of i])``):

1. from the settled rest state, run gait i for `settle_duration_s` (the evaluator's settle);
2. chain K = `measure_duration_s` / `primitive_duration_s` primitives of gait i, as a planner
   repeating it would; the full simulator + CPG state at the end of each is a snapshot;
3. from every snapshot, run each other gait j for one primitive, carrying the CPG state over
   (exactly what `gaitplan.plan.propagation.PhysicsPropagator` simulates for a child edge);
4. the entry (i, j) is the mean and covariance of the relative pose (start: the pose at the
   end of gait i's primitive, as the planner's parent node has it; end: the end of gait j's)
   over the K × `n_starts` switches, like the steady transition's windows.

One row (gait i) is one task on the `gaitplan.workers` pool: 1 settle rollout, K chained
primitives and one batched rollout of K × n_starts × (n − 1) primitives.

The from-rest row (schema version 3) is what a plan's first edge does: from the settled rest
state, each gait j for one primitive, from `FROM_REST_STARTS` CPG starts (``initial_state`` drawn
from ``SeedSequence([seed, REST_STREAM])``, as a planner's start is one such draw); the entry is
the mean and covariance of the relative pose from the rest pose to the primitive's end. It is
one more task: one batched rollout of n × `FROM_REST_STARTS` primitives.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from functools import partial

import numpy as np

from gaitplan.errors import InputError
from gaitplan.evaluate.measure import transition_from_windows
from gaitplan.evaluate.outcome import Transition
from gaitplan.evaluate.simulator import RobotSimulator, Trace
from gaitplan.geometry import relative_pose, wrap_angle
from gaitplan.library.format import GaitLibrary, SwitchTable
from gaitplan.robots import get_robot
from gaitplan.robots.spec import RobotSpec
from gaitplan.workers import make_pool, run_each

SwitchProgress = Callable[[int, int], None]
"""``progress(rows_done, rows_total)``: one row = every switch out of one gait, and the
from-rest row."""

FROM_REST_STARTS = 8  # CPG starts per gait in the from-rest row (a covariance needs 2 or more)
REST_STREAM = 2**32  # the from-rest row's seed stream (a pair row's is its gait's bin)


@dataclasses.dataclass(frozen=True)
class RestRow:
    """Every gait's first primitive from rest: `transitions[j]`, and what it cost."""

    transitions: tuple[Transition, ...]
    n_simulated: int
    n_dropped: int


@dataclasses.dataclass(frozen=True)
class SwitchRow:
    """Every switch out of gait `i`: `transitions[j]` (None at j == i), and what it cost."""

    i: int
    transitions: tuple[Transition | None, ...]
    n_simulated: int  # primitives simulated (the chain of gait i and every switch)
    n_dropped: int  # switches whose simulation diverged (left out of the statistics)


def n_snapshots(spec: RobotSpec) -> int:
    """Switches per start and pair: one per primitive of the evaluator's measurement period."""
    return max(2, int(round(spec.measure_duration_s / spec.primitive_duration_s)))


def _end_pose(trace: Trace) -> np.ndarray:
    """Pose (x m, y m, heading rad) at each row's last sample ``(B, 3)``."""
    return np.column_stack([trace.reference_xy_m[:, -1], trace.heading_rad[:, -1]])


def switch_row(
    simulator: RobotSimulator, params: np.ndarray, bins: tuple[int, ...], i: int, seed: int
) -> SwitchRow:
    """Switches out of gait `i` of a library whose gaits have parameters `params` ``(n,
    n_params)`` and bins `bins`, simulated in `simulator` (see the module docstring)."""
    spec = simulator.spec
    n = len(params)
    rng = np.random.default_rng(np.random.SeedSequence([seed, bins[i]]))
    cpg = np.stack([simulator.cpg.initial_state(rng) for _ in range(spec.n_starts)])
    gait_i = np.repeat(params[i : i + 1], spec.n_starts, axis=0)
    steady = simulator.rollout(
        simulator.rest_state, cpg, gait_i, simulator.steps(spec.settle_duration_s)
    )
    physics, cpg = steady.physics_state, steady.cpg_state
    diverged = steady.trace.diverged.copy()
    k = n_snapshots(spec)
    n_steps = simulator.steps(spec.primitive_duration_s)
    snapshots = []  # (physics, cpg, pose, diverged) after each primitive of gait i
    for _ in range(k):
        chain = simulator.rollout(physics, cpg, gait_i, n_steps)
        physics, cpg = chain.physics_state, chain.cpg_state
        diverged |= chain.trace.diverged
        snapshots.append((physics, cpg, _end_pose(chain.trace), diverged.copy()))
    start_physics = np.concatenate([s[0] for s in snapshots])  # (K·S, nstate)
    start_cpg = np.concatenate([s[1] for s in snapshots])
    start_pose = np.concatenate([s[2] for s in snapshots])
    start_bad = np.concatenate([s[3] for s in snapshots])
    others = [j for j in range(n) if j != i]
    m = len(start_physics)
    switched = simulator.rollout(
        np.tile(start_physics, (len(others), 1)),
        np.tile(start_cpg, (len(others), 1)),
        np.repeat(params[others], m, axis=0),
        n_steps,
    )
    trace = switched.trace
    first_heading = trace.heading_rad[:, 0]
    start = np.tile(start_pose, (len(others), 1))
    end = _end_pose(trace)
    # each trace unwraps its own heading: continue it from the parent's (a travel-direction
    # heading also differs between the parent's last window and the child's first)
    end[:, 2] = start[:, 2] + wrap_angle(first_heading - start[:, 2]) + (end[:, 2] - first_heading)
    rel = relative_pose(start, end, wrap=False)
    bad = np.tile(start_bad, len(others)) | trace.diverged
    row: list[Transition | None] = [None] * n
    dropped = 0
    for c, j in enumerate(others):
        block = slice(c * m, (c + 1) * m)
        keep = ~bad[block]
        dropped += int((~keep).sum())
        row[j] = transition_from_windows(rel[block][keep], spec.primitive_duration_s)
    return SwitchRow(i, tuple(row), k * spec.n_starts * (1 + len(others)), dropped)


def from_rest_row(simulator: RobotSimulator, params: np.ndarray, seed: int) -> RestRow:
    """Every gait of `params` ``(n, n_params)`` for one primitive from `simulator`'s rest state
    (see the module docstring)."""
    spec = simulator.spec
    n, k = len(params), FROM_REST_STARTS
    rng = np.random.default_rng(np.random.SeedSequence([seed, REST_STREAM]))
    cpg = np.stack([simulator.cpg.initial_state(rng) for _ in range(k)])
    rest = simulator.rest_state
    run = simulator.rollout(
        rest, np.tile(cpg, (n, 1)), np.repeat(params, k, axis=0),
        simulator.steps(spec.primitive_duration_s),
    )  # fmt: skip
    trace = run.trace
    pose = simulator.pose_of(rest)
    start = np.tile([pose.x, pose.y, pose.theta], (n * k, 1))
    end = _end_pose(trace)
    first_heading = trace.heading_rad[:, 0]
    end[:, 2] = start[:, 2] + wrap_angle(first_heading - start[:, 2]) + (end[:, 2] - first_heading)
    rel = relative_pose(start, end, wrap=False)
    row, dropped = [], 0
    for j in range(n):
        keep = ~trace.diverged[j * k : (j + 1) * k]
        dropped += int((~keep).sum())
        row.append(
            transition_from_windows(rel[j * k : (j + 1) * k][keep], spec.primitive_duration_s)
        )
    return RestRow(tuple(row), n * k, dropped)


def _simulator(robot: str, world_record: dict | None) -> RobotSimulator:
    """A pool worker's simulator: the library's robot in the world it was learned in."""
    from gaitplan.worlds import EARTH, world_from_record

    world = EARTH if world_record is None else world_from_record(world_record, "library world")
    return RobotSimulator(get_robot(robot), world=world)


def compute_switches(
    library: GaitLibrary,
    spec: RobotSpec | None = None,
    *,
    seed: int | None = None,
    workers: int | None = None,
    executor: str = "local",
    address: str | None = None,
    progress: SwitchProgress | None = None,
) -> SwitchTable:
    """The switch table of `library` (its robot `spec`, default the registered one), one row
    per task on `workers` workers (default: one per core) of the `executor` (``local`` or
    ``ray`` at `address`); `seed` defaults to the library's run seed. The result does not
    depend on the executor or the worker count. A pair all of whose switches diverged gets a
    zero transition (counted in `n_dropped`). The table has its from-rest row (one more task,
    counted in `progress` as a row)."""
    spec = spec if spec is not None else get_robot(library.robot)
    seed = library.provenance.seed if seed is None else seed
    n = len(library.gaits)
    params = np.array([g.params for g in library.gaits], dtype=float).reshape(n, spec.n_params)
    bins = tuple(g.bin for g in library.gaits)
    rows: list[SwitchRow | None] = [None] * n
    rest = RestRow((), 0, 0)
    if n == 1:
        rows[0] = SwitchRow(0, (None,), 0, 0)
    tasks = n + 1 if n > 1 else n  # the pair rows and the from-rest row
    if progress is not None:
        progress(0, tasks)
    if n:
        calls = [(from_rest_row, (params, seed))]
        calls += [(switch_row, (params, bins, i, seed)) for i in range(n if n > 1 else 0)]
        setup = partial(_simulator, spec.reference, library.world)
        for row in run_each(executor, calls, workers, setup, address, progress):
            if isinstance(row, RestRow):
                rest = row
            else:
                rows[row.i] = row
    return SwitchTable(
        seed=seed,
        n_starts=spec.n_starts,
        n_snapshots=n_snapshots(spec),
        n_simulated=sum(r.n_simulated for r in rows) + rest.n_simulated,
        n_dropped=sum(r.n_dropped for r in rows) + rest.n_dropped,
        transitions=tuple(r.transitions for r in rows),
        from_rest=rest.transitions,
        n_rest_starts=FROM_REST_STARTS,
    )


def add_from_rest(
    library: GaitLibrary,
    spec: RobotSpec | None = None,
    *,
    executor: str = "local",
    address: str | None = None,
    progress: SwitchProgress | None = None,
    **_unused,
) -> GaitLibrary:
    """A version-2 `library` (its pair table kept) with the from-rest row added: schema version
    3 for n × `FROM_REST_STARTS` primitives instead of the whole table's (one task, on the
    `executor`; the row is the one `compute_switches` computes, same seed)."""
    table = library.switch
    if table is None:
        raise InputError(
            "from_rest_only: the library has no switch table to keep", "from_rest_only"
        )
    spec = spec if spec is not None else get_robot(library.robot)
    n = len(library.gaits)
    params = np.array([g.params for g in library.gaits], dtype=float).reshape(n, spec.n_params)
    rest = RestRow((), 0, 0)
    if progress is not None:
        progress(0, 1)
    if n:
        setup = partial(_simulator, spec.reference, library.world)
        with make_pool(executor, 1, setup, address) as pool:
            pool.submit(from_rest_row, params, table.seed)
            while pool.n_pending:
                for result in pool.wait_any():
                    rest = result.value()
    if progress is not None:
        progress(1, 1)
    upgraded = dataclasses.replace(
        table,
        n_simulated=table.n_simulated + rest.n_simulated,
        n_dropped=table.n_dropped + rest.n_dropped,
        from_rest=rest.transitions,
        n_rest_starts=FROM_REST_STARTS,
    )
    return dataclasses.replace(library, switch=upgraded)


def add_switches(library: GaitLibrary, spec: RobotSpec | None = None, **options) -> GaitLibrary:
    """`library` with its switch table computed (schema version 3: the pairs and the from-rest
    row); its gaits unchanged.
    `options` (seed, workers, executor, address, progress) as `compute_switches`'."""
    return dataclasses.replace(library, switch=compute_switches(library, spec, **options))
