"""Benchmark jobs: every (scenario, control set, planner, run) as an isolated `gaitplan solve`.

Each run is its own process, so a crash, a hang or a blow-up costs that run only: it is
recorded as failed and the rest complete. Finished runs keep their JSON in the output folder,
so re-running the same command resumes.
"""

from __future__ import annotations

import json
import subprocess
import sys
import time
from collections.abc import Callable, Iterable
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path

from gaitplan.plan.controls import RANDOM_CONTROL_SETS
from gaitplan.plan.scenario import load_scenario

INFORMED_PLANNERS = {"astar"}  # planners that need the control set's expected transitions


@dataclass(frozen=True)
class Job:
    scenario: str  # path
    scenario_name: str  # the scenario file's `name`
    control_set: str  # random-cpg | random-torque | library path
    planner: str
    run: int
    time_limit_s: float

    @property
    def control_name(self) -> str:
        return (
            self.control_set
            if self.control_set in RANDOM_CONTROL_SETS
            else Path(self.control_set).stem
        )

    @property
    def key(self) -> str:
        return f"{self.scenario_name}__{self.control_name}__{self.planner}__run{self.run}"

    def command(self, out_dir: Path) -> list[str]:
        cmd = [
            sys.executable, "-m", "gaitplan.cli", "solve", self.scenario,
            "--planner", self.planner,
            "--time-limit", str(self.time_limit_s),
            "--out", str(out_dir / f"{self.key}.json"),
            "--rrd", str(out_dir / f"{self.key}.rrd"),
        ]  # fmt: skip
        if self.control_set in RANDOM_CONTROL_SETS:
            cmd += ["--control-set", self.control_set, "--control-seed", str(self.run)]
        else:
            cmd += ["--library", self.control_set]
        return cmd


@dataclass(frozen=True)
class RunRecord:
    job: Job
    ok: bool  # the run finished and wrote its result
    failure: str | None  # crash / timeout / error message when not ok
    result: dict | None
    wall_time_s: float

    @property
    def solved(self) -> bool:
        return bool(self.result) and self.result["status"] == "solved"

    @property
    def reached_goal(self) -> bool:
        return bool(self.result) and bool(self.result["executed"]["reached_goal"])


def make_jobs(
    scenarios: Iterable[str],
    control_sets: Iterable[str],
    planners: Iterable[str],
    runs: int,
    time_limit_s: float,
) -> list[Job]:
    """Random control sets run `runs` times (seeds 0..runs-1); libraries once (deterministic).

    Informed planners need expected transitions, which random sets lack: those pairs are skipped.
    """
    jobs = []
    for scenario in scenarios:
        name = load_scenario(scenario).name
        for control in control_sets:
            for planner in planners:
                if planner in INFORMED_PLANNERS and control in RANDOM_CONTROL_SETS:
                    continue
                repeats = runs if control in RANDOM_CONTROL_SETS else 1
                jobs.extend(
                    Job(scenario, name, control, planner, r, time_limit_s) for r in range(repeats)
                )
    return jobs


Runner = Callable[[Job, Path, float], RunRecord]


def run_in_subprocess(
    job: Job, out_dir: Path, hard_timeout_s: float, command: list[str] | None = None
) -> RunRecord:
    result_path = out_dir / f"{job.key}.json"
    if result_path.exists():
        return RunRecord(job, True, None, json.loads(result_path.read_text()), 0.0)
    t0 = time.perf_counter()
    try:
        proc = subprocess.run(
            command or job.command(out_dir), capture_output=True, text=True, timeout=hard_timeout_s
        )
    except subprocess.TimeoutExpired:
        return RunRecord(
            job, False, f"killed after {hard_timeout_s:g} s", None, time.perf_counter() - t0
        )
    wall = time.perf_counter() - t0
    if proc.returncode in (0, 2) and result_path.exists():
        return RunRecord(job, True, None, json.loads(result_path.read_text()), wall)
    tail = (proc.stderr.strip().splitlines() or [f"exit code {proc.returncode}"])[-1]
    return RunRecord(job, False, f"exit code {proc.returncode}: {tail[:200]}", None, wall)


def run_jobs(
    jobs: list[Job],
    out_dir: Path,
    workers: int,
    grace_s: float = 120.0,
    on_done: Callable[[RunRecord], None] | None = None,
    command_for: Callable[[Job], list[str] | None] | None = None,
) -> list[RunRecord]:
    """Run all jobs on `workers` parallel processes; records come back in job order."""
    out_dir.mkdir(parents=True, exist_ok=True)
    records: dict[Job, RunRecord] = {}
    with ThreadPoolExecutor(max_workers=workers) as pool:
        futures = {
            pool.submit(
                run_in_subprocess,
                job,
                out_dir,
                job.time_limit_s + grace_s,
                command_for(job) if command_for else None,
            ): job
            for job in jobs
        }
        for future in as_completed(futures):
            record = future.result()
            records[futures[future]] = record
            if on_done is not None:
                on_done(record)
    return [records[j] for j in jobs]
