"""Benchmark outputs: a tidy CSV, a markdown table laid out like the thesis' Table 5.1, and
OMPL benchmark logs turned into the SQLite database Planner Arena opens."""

from __future__ import annotations

import csv
import io
import platform
import subprocess
import sys
import time
from collections import defaultdict
from collections.abc import Iterable
from pathlib import Path

from gaitplan import __version__
from gaitplan.bench.jobs import RunRecord
from gaitplan.files import write_atomic, write_via

CSV_COLUMNS = (
    "scenario", "world", "control_set", "planner", "run", "ok", "failure", "status", "reached_goal", "collided",
    "nodes_expanded", "physics_propagations", "wall_time_s", "path_duration_s", "path_length_m", "final_distance_m",
    "attempts",
)  # fmt: skip


def row(record: RunRecord) -> dict:
    """One CSV row; "" where a crashed run or a run without a plan has no value."""
    r = record.result
    if r is None:
        return {
            **_job_columns(record),
            "status": "crashed", "reached_goal": False, "collided": False, "nodes_expanded": "",
            "physics_propagations": "", "wall_time_s": record.wall_time_s, "path_duration_s": "",
            "path_length_m": "", "final_distance_m": "",
        }  # fmt: skip
    return {
        **_job_columns(record),
        "status": r.status,
        "reached_goal": r.reached_goal,
        "collided": r.collided,
        "nodes_expanded": r.nodes_expanded,
        "physics_propagations": r.physics_propagations,
        "wall_time_s": r.wall_time_s,
        "path_duration_s": "" if r.path_duration_s is None else r.path_duration_s,
        "path_length_m": "" if r.path_length_m is None else r.path_length_m,
        "final_distance_m": r.final_distance_m,  # None (written "") without an execution
    }


def _job_columns(record: RunRecord) -> dict:
    return {
        "scenario": record.job.scenario_name,
        "world": record.job.world.name,
        "control_set": record.job.control_name,
        "planner": record.job.planner,
        "run": record.job.run,
        "ok": record.ok,
        "failure": record.failure or "",
        "attempts": record.attempts,
    }


def write_outputs(records: list[RunRecord], out_dir: Path, time_limit_s: float) -> str:
    """results.csv, table.md, ompl-logs/ and benchmark.db in `out_dir`; returns the table."""
    write_csv(records, out_dir / "results.csv")
    table = markdown_table(records)
    write_atomic(out_dir / "table.md", table + "\n")
    (out_dir / "ompl-logs").mkdir(parents=True, exist_ok=True)
    ompl_database(ompl_logs(records, out_dir / "ompl-logs", time_limit_s), out_dir / "benchmark.db")
    return table


def write_csv(records: list[RunRecord], path: Path) -> None:
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=CSV_COLUMNS)
    writer.writeheader()
    for r in records:
        writer.writerow(row(r))
    write_atomic(path, buffer.getvalue())


def markdown_table(records: list[RunRecord]) -> str:
    """Rows control set × planner, columns scenarios; cell = success %, mean nodes, mean
    physics propagations, mean wall s."""
    return goal_table(
        (
            r.job.control_name,
            r.job.planner,
            r.job.scenario_name,
            r.reached_goal,
            r.result.nodes_expanded if r.result else None,
            r.result.physics_propagations if r.result else None,
            r.result.wall_time_s if r.result else r.wall_time_s,
        )
        for r in records
    )


# one run in the per-goal table: control set, planner, scenario, reached_goal, nodes expanded
# and physics propagations (None: no result), wall time s
TableRun = tuple[str, str, str, bool, "int | None", "int | None", float]


def goal_table(runs: Iterable[TableRun]) -> str:
    """The benchmark's table from ``(control set, planner, scenario, reached_goal, nodes expanded
    or None, physics propagations or None, wall s)`` per run: rows control set × planner,
    columns scenarios (free ones last)."""
    groups: dict[tuple[str, str], dict[str, list[tuple]]] = defaultdict(lambda: defaultdict(list))
    for control, planner, scenario, *outcome in runs:
        groups[(control, planner)][scenario].append(outcome)
    scenarios = sorted({s for by in groups.values() for s in by}, key=_scenario_order)
    lines = [
        "| control set | planner | " + " | ".join(scenarios) + " |",
        "|---|---|" + "---|" * len(scenarios),
    ]
    for (control, planner), by_scenario in sorted(groups.items()):
        cells = []
        for s in scenarios:
            outcomes = by_scenario.get(s, [])
            if not outcomes:
                cells.append("–")
                continue
            success = 100.0 * sum(reached for reached, *_ in outcomes) / len(outcomes)
            mean_nodes = _mean_text([n for _, n, _, _ in outcomes if n is not None])
            mean_props = _mean_text([p for _, _, p, _ in outcomes if p is not None])
            mean_wall = sum(w for *_, w in outcomes) / len(outcomes)
            cells.append(f"{success:.0f}% · {mean_nodes} · {mean_props} · {mean_wall:.0f}s")
        lines.append(f"| {control} | {planner} | " + " | ".join(cells) + " |")
    lines.append("")
    lines.append(
        "Cell: executed success rate · mean nodes expanded · mean physics propagations (edges "
        "simulated in MuJoCo: what a run costs) · mean wall time per run."
    )
    return "\n".join(lines)


def _mean_text(values: list[int]) -> str:
    return f"{sum(values) / len(values):.0f}" if values else "–"


def _scenario_order(name: str) -> tuple[int, str]:
    return (1 if name.startswith("free-") else 0, name)


def ompl_logs(records: list[RunRecord], out_dir: Path, time_limit_s: float) -> list[Path]:
    """One OMPL benchmark log per scenario (experiment); planner = '<planner> [<control set>]'."""
    by_scenario: dict[str, dict[str, list[RunRecord]]] = defaultdict(lambda: defaultdict(list))
    for r in records:
        by_scenario[r.job.scenario_name][f"{r.job.planner}[{r.job.control_name}]"].append(r)
    paths = []
    properties = [
        ("time", "REAL"), ("solved", "BOOLEAN"), ("correct solution", "BOOLEAN"),
        ("approximate solution", "BOOLEAN"), ("graph states", "INTEGER"),
        ("physics propagations", "INTEGER"), ("path duration", "REAL"), ("solution length", "REAL"),
        ("final distance", "REAL"), ("crashed", "BOOLEAN"), ("memory", "REAL"),
    ]  # fmt: skip
    for scenario, planners in sorted(by_scenario.items()):
        runs_total = sum(r.wall_time_s for rs in planners.values() for r in rs)
        lines = [
            f"gaitplan version {__version__}",
            f"Experiment {scenario}",
            "0 experiment properties",
            f"Running on {platform.node() or 'localhost'}",
            f"Starting at {time.strftime('%Y-%m-%d %H:%M:%S')}",
            "<<<|",
            f"gaitplan benchmark, scenario {scenario}",
            "|>>>",
            "<<<|",
            f"{platform.processor() or platform.machine()}",
            "|>>>",
            "0 is the random seed",
            f"{time_limit_s:g} seconds per run",
            "0 MB per run",
            f"{max(len(rs) for rs in planners.values())} runs per planner",
            f"{runs_total:.3f} seconds spent to collect the data",
            "0 enum types",
            f"{len(planners)} planners",
        ]
        for planner, runs in sorted(planners.items()):
            lines += [planner, "0 common properties", f"{len(properties)} properties for each run"]
            lines += [f"{name} {kind}" for name, kind in properties]
            lines.append(f"{len(runs)} runs")
            for r in runs:
                d = row(r)
                solved = r.solved
                values = [
                    d["wall_time_s"], int(solved), int(r.reached_goal), 0, d["nodes_expanded"] or 0,
                    d["physics_propagations"] or 0, d["path_duration_s"] if solved else "nan",
                    d["path_length_m"] if solved else "nan", d["final_distance_m"] if d["final_distance_m"] != "" else "nan",
                    int(not r.ok), 0,
                ]  # fmt: skip
                lines.append("".join(f"{v}; " for v in values))
            lines.append(".")
        path = out_dir / f"ompl-log-{scenario}.log"
        write_atomic(path, "\n".join(lines) + "\n")
        paths.append(path)
    return paths


def ompl_database(logs: list[Path], database: Path) -> None:
    """Convert logs with OMPL's own `ompl_benchmark_statistics` (what Planner Arena reads)."""
    write_via(
        database,
        lambda tmp: subprocess.run(
            [
                sys.executable,
                "-m",
                "ompl.ompl_benchmark_statistics",
                *map(str, logs),
                "-d",
                str(tmp),
            ],
            check=True,
            capture_output=True,
        ),
    )
