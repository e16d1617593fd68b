"""Benchmark jobs: every (scenario, control set, planner, run) planned in a process of its own.

A job is planned by `run_planning_job`, which writes the run's result JSON (the `gaitplan solve
--out` format) and recording into the output folder. Each run is its own process, so a crash, a
hang or a blow-up costs that run only: it is recorded as failed and the rest complete. Finished
runs keep their JSON, so re-running the same command resumes.

`run_jobs` hands the runs to a `gaitplan.workers` pool (local processes or Ray actors); a pool
worker starts each run's process on its own machine and enforces the time limit there. A pool
worker that dies itself (a Ray node lost) has its run retried by the pool, and the run's record
says how often it was tried (`RunRecord.attempts`). On a cluster the output folder must be on a
file system every node shares.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace
from pathlib import Path

from gaitplan.errors import GaitplanError, InputError
from gaitplan.isolated import Isolated, call_payload, outcome, run_isolated
from gaitplan.library import load_library, write_json_atomic
from gaitplan.plan import PLANNERS, get_planner, load_problem, load_scenario, solve
from gaitplan.plan.controls import RANDOM_CONTROL_SETS
from gaitplan.plan.problem import world_mismatch
from gaitplan.plan.solve import SolveRequest
from gaitplan.robots import get_robot
from gaitplan.viz import write_recording
from gaitplan.workers import WorkerLost, make_pool
from gaitplan.worlds import World


@dataclass(frozen=True)
class Job:
    scenario: str  # path
    scenario_name: str  # the scenario file's `name`
    control_set: str  # random-cpg | random-torque | library path
    planner: str
    run: int  # also the seed of a random control set
    time_limit_s: float
    world: World  # where it is planned and executed: the scenario's `world:` or the benchmark's

    @property
    def control_name(self) -> str:
        return (
            self.control_set
            if self.control_set in RANDOM_CONTROL_SETS
            else Path(self.control_set).stem
        )

    @property
    def key(self) -> str:
        """File stem of the run's outputs; names the world unless it is the default Earth."""
        key = f"{self.scenario_name}__{self.control_name}__{self.planner}__run{self.run}"
        return key if self.world.is_default else f"{key}__world-{self.world.world_hash()}"


@dataclass(frozen=True)
class JobResult:
    """What the tables need of one finished run (read from its result JSON)."""

    status: str  # solved | failed | timeout
    reached_goal: bool  # the executed plan reached the goal
    collided: bool
    nodes_expanded: int
    physics_propagations: int
    wall_time_s: float  # planning wall time
    path_duration_s: float | None  # None without a plan
    path_length_m: float | None  # along the plan's waypoints; None without a plan
    final_distance_m: float | None  # of the execution; None without a plan

    @classmethod
    def from_result_dict(cls, d: dict) -> JobResult:
        """From `PlanResult.to_dict()`, as written to the run's JSON."""
        executed, plan, w = d["executed"], d["plan"], d["waypoints"]
        return cls(
            status=d["status"],
            reached_goal=bool(executed["reached_goal"]),
            collided=bool(executed.get("collided", False)),
            nodes_expanded=d["nodes_expanded"],
            physics_propagations=d["physics_propagations"],
            wall_time_s=d["wall_time_s"],
            path_duration_s=sum(p["duration_s"] for p in plan) if plan else None,
            path_length_m=(
                sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(w, w[1:]))
                if plan
                else None
            ),
            final_distance_m=executed.get("final_distance_m"),
        )


@dataclass(frozen=True)
class RunRecord:
    job: Job
    ok: bool  # the run finished and wrote its result
    failure: str | None  # crash / timeout / error message when not ok
    result: JobResult | None
    wall_time_s: float  # of the whole run, process start-up included
    attempts: int = 1  # > 1: the pool worker running it died and the run was retried

    @property
    def solved(self) -> bool:
        return self.result is not None and self.result.status == "solved"

    @property
    def reached_goal(self) -> bool:
        return self.result is not None and self.result.reached_goal


def make_jobs(
    scenarios: Iterable[str],
    control_sets: Iterable[str],
    planners: Iterable[str],
    runs: int,
    time_limit_s: float,
    world: World | None = None,
) -> list[Job]:
    """Random control sets run `runs` times (seeds 0..runs-1); libraries once (deterministic).

    Every run is planned and executed in `world`, or in its scenario's `world:` when None.
    Planners that need expected transitions cannot use random sets: those pairs are skipped.
    Every scenario, control set and planner is checked before any job exists, and so is every
    library's world against its scenarios' (a benchmark plans only with a world's own library).
    """
    loaded = {scenario: load_scenario(scenario) for scenario in scenarios}
    worlds = {s: world or sc.world for s, sc in loaded.items()}
    control_sets, planners = list(control_sets), list(planners)
    for c in control_sets:
        if c not in RANDOM_CONTROL_SETS and not Path(c).is_file():
            raise InputError(
                f"--control-sets: {c!r} is neither {' nor '.join(RANDOM_CONTROL_SETS)} nor a library file"
            )
        if c not in RANDOM_CONTROL_SETS:
            _check_library_world(c, loaded, worlds, world is not None)
    for p in planners:
        if p not in PLANNERS:
            raise InputError(
                f"--planners: unknown planner {p!r}; expected one of {', '.join(PLANNERS)}"
            )
    jobs = []
    for scenario, sc in loaded.items():
        for control in control_sets:
            for planner in planners:
                if get_planner(planner).needs_expectations and control in RANDOM_CONTROL_SETS:
                    continue
                repeats = runs if control in RANDOM_CONTROL_SETS else 1
                jobs.extend(
                    Job(scenario, sc.name, control, planner, r, time_limit_s, worlds[scenario])
                    for r in range(repeats)
                )
    return jobs


def _check_library_world(
    library_path: str, scenarios: dict, worlds: dict[str, World], world_given: bool
) -> None:
    """InputError (one line) if the library was learned in another world than a run's."""
    for path, sc in scenarios.items():
        try:
            library = load_library(library_path, get_robot(sc.robot))
        except GaitplanError as exc:
            raise InputError(f"--control-sets: {library_path}: {exc}") from None
        mismatch = world_mismatch(library.learned_in, worlds[path])
        if mismatch is not None:
            where = "--world" if world_given else f"{path}'s world:"
            raise InputError(
                f"--control-sets: library {library_path} was learned in world "
                f"{mismatch['library']} ({mismatch['library_hash']}) but {where} is "
                f"{mismatch['scenario']} ({mismatch['scenario_hash']}); give that world's library"
            )


def result_path(job: Job, out_dir: Path) -> Path:
    return out_dir / f"{job.key}.json"


def run_planning_job(job: Job, out_dir: Path) -> JobResult:
    """Plan and execute one job as `gaitplan solve` would; write its JSON and recording."""
    random_set = job.control_set in RANDOM_CONTROL_SETS
    scenario = replace(load_scenario(job.scenario), world=job.world)
    problem = load_problem(
        scenario,
        library_path=None if random_set else job.control_set,
        control_set=job.control_set if random_set else None,
        control_seed=job.run,
    )
    request = SolveRequest.of(problem, planner=job.planner, time_limit_s=job.time_limit_s)
    solution = solve(problem, request)
    write_recording(solution, out_dir / f"{job.key}.rrd")
    result = solution.result.to_dict()
    write_json_atomic(result_path(job, out_dir), result)
    return JobResult.from_result_dict(result)


RunJob = Callable[[Job, Path], JobResult]


def run_in_child(job: Job, out_dir: Path, hard_timeout_s: float, run_job: RunJob) -> RunRecord:
    """`run_job(job, out_dir)` in a fresh process, killed after `hard_timeout_s`; a job whose
    result JSON exists is not run again."""
    done = _read_back(job, out_dir)
    if done is not None:
        return done
    payload = call_payload(run_job, job, out_dir)
    return _record(job, run_isolated(None, payload, hard_timeout_s), hard_timeout_s)


def _read_back(job: Job, out_dir: Path) -> RunRecord | None:
    """The record of a run whose result JSON exists (it is not run again), else None."""
    path = result_path(job, out_dir)
    if not path.exists():
        return None
    return RunRecord(job, True, None, JobResult.from_result_dict(json.loads(path.read_text())), 0.0)


def _record(job: Job, isolated: Isolated, hard_timeout_s: float) -> RunRecord:
    """A run's record from how its process ended."""
    if isolated.timed_out:
        return RunRecord(
            job, False, f"killed after {hard_timeout_s:g} s", None, isolated.wall_time_s
        )
    ok, value = outcome(isolated)
    if ok:
        return RunRecord(job, True, None, value, isolated.wall_time_s)
    failure = value[:200] if value else f"exit code {isolated.exit_code}"
    return RunRecord(job, False, failure, None, isolated.wall_time_s)


def run_jobs(
    jobs: list[Job],
    out_dir: Path,
    workers: int | None,
    grace_s: float = 120.0,
    on_done: Callable[[RunRecord], None] | None = None,
    run_job: RunJob = run_planning_job,
    executor: str = "local",
    address: str | None = None,
) -> list[RunRecord]:
    """Run all jobs on `workers` workers of the `executor` (``local`` or ``ray`` at `address`;
    None: every core / CPU), each in its own process killed `grace_s` after its time limit;
    records come back in job order. `run_job` must be importable by name. A pool worker only
    starts each run's process (`gaitplan.isolated`: the run travels pickled, so the worker
    imports none of planning); a run whose result JSON exists is read back, not run."""
    out_dir = Path(out_dir).absolute()  # a worker's working directory may be another one
    out_dir.mkdir(parents=True, exist_ok=True)
    jobs_of: dict[int, Job] = {}
    timeouts: dict[Job, float] = {}
    records: dict[Job, RunRecord] = {}
    with make_pool(executor, workers, None, address) as pool:
        for job in jobs:
            done = _read_back(job, out_dir)
            if done is not None:
                records[job] = done
                if on_done is not None:
                    on_done(done)
                continue
            hard_timeout_s = job.time_limit_s + grace_s
            payload = call_payload(run_job, _absolute(job), out_dir)
            jobs_of[pool.submit(run_isolated, payload, hard_timeout_s)] = job
            timeouts[job] = hard_timeout_s
        while pool.n_pending:
            for result in pool.wait_any():
                job = jobs_of[result.task_id]
                if isinstance(result.error, WorkerLost):
                    record = RunRecord(job, False, str(result.error), None, 0.0, result.attempts)
                else:
                    record = _record(job, result.value(), timeouts[job])
                    record = replace(record, attempts=result.attempts)
                records[job] = record
                if on_done is not None:
                    on_done(record)
    return [records[j] for j in jobs]


def _absolute(job: Job) -> Job:
    """`job` with absolute scenario and library paths (a worker's working directory may differ)."""
    control = job.control_set
    if control not in RANDOM_CONTROL_SETS:
        control = str(Path(control).absolute())
    return replace(job, scenario=str(Path(job.scenario).absolute()), control_set=control)
