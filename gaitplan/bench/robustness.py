"""The robustness benchmark: every scenario × executor × disturbance, N draws each.

A cell (scenario, executor, disturbance) plans the scenario in the nominal model, prepares the
executor once (a policy is computed once per cell) and executes draws 0..N-1 (draw k from
``SeedSequence([seed, k])``, the same worlds for every executor). Cells run on the worker pool
(`local` or `ray`); each finished cell is written to ``cells/<key>.json`` at once, so a killed
run resumes where it stopped (a cell already on disk with the same settings is not run again).
Outputs: ``results.csv`` (one row per draw), ``table.md`` (success rate with a 90 % Wilson
interval per scenario × executor × disturbance, and per robot) and ``success.png`` (success
against disturbance level, one panel per robot).
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gaitplan.files import load_json, write_atomic, write_json_atomic
from gaitplan.workers import WorkerLost, make_pool

WILSON_Z = 1.6448536269514722  # two-sided 90 %
COLUMNS = (
    "scenario", "robot", "executor", "disturbance", "clearance_m", "planned_clearance_m", "draw",
    "reached_goal", "collided", "tipped", "time_to_goal_s", "min_distance_m", "replans", "decisions", "latency_p95_s",
    "latency_max_s", "primitive_s", "plan_status", "plan_duration_s", "first_error_m",
    "halving_primitives", "checks", "check_latency_max_s", "physics",
)  # fmt: skip
# `decisions` and their latency: the decisions that chose a gait for a new primitive;
# `checks`: the checks within a primitive that let the running gait carry on; `physics`: the
# guess an identifying executor (``sysid``) found likeliest at the end (empty otherwise)


@dataclass(frozen=True)
class Cell:
    scenario: str  # absolute path
    executor: str
    disturbance: str  # a preset name or an absolute path
    draws: int
    seed: int
    clearance_m: float = 0.0
    adapt: str = "none"

    @property
    def key(self) -> str:
        name = Path(self.scenario).stem
        dist = Path(self.disturbance).stem
        executor = self.executor if self.adapt == "none" else f"{self.executor}+{self.adapt}"
        identity = dict(self.__dict__)
        if identity["adapt"] == "none":  # cells made before adaptation keep their names
            del identity["adapt"]
        digest = hashlib.sha256(json.dumps(identity, sort_keys=True).encode()).hexdigest()
        return f"{name}-{executor}-{dist}-{digest[:10]}"


def wilson_interval(successes: int, n: int, z: float = WILSON_Z) -> tuple[float, float]:
    """The Wilson score interval of a binomial rate (90 % by default)."""
    if n == 0:
        return (0.0, 1.0)
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return (max(0.0, centre - half), min(1.0, centre + half))


def run_cell(_state, cell: Cell) -> list[dict]:
    """Plan and execute one cell; one row per draw (the pool's call)."""
    from gaitplan.plan import SolveRequest, load_problem, solve
    from gaitplan.plan.disturbance import load_disturbance

    problem = load_problem(cell.scenario)
    request = SolveRequest.of(
        problem,
        executor=cell.executor,
        disturbance=load_disturbance(cell.disturbance),
        draws=cell.draws,
        seed=cell.seed,
        clearance_m=cell.clearance_m,
        adapt=cell.adapt,
    )
    solution = solve(problem, request)
    result = solution.result
    robot = solution.world.spec.name
    primitive_s = solution.controls.duration_s
    plan_s = sum(d for _, d in result.plan)
    rows = []
    executions = result.executions or [None] * cell.draws
    for k, ex in enumerate(executions):
        decisions = [] if ex is None else [d for d in ex.decisions if not d.continued]
        latencies = [d.latency_s for d in decisions]
        checks = [] if ex is None else [d.latency_s for d in ex.decisions if d.continued]
        rows.append(
            {
                "scenario": result.scenario,
                "robot": robot,
                "executor": cell.executor
                if cell.adapt == "none"
                else f"{cell.executor}+{cell.adapt}",
                "disturbance": Path(cell.disturbance).stem,
                "clearance_m": cell.clearance_m,
                "planned_clearance_m": result.clearance_m,
                "draw": k,
                "reached_goal": bool(ex is not None and ex.reached_goal),
                "collided": bool(ex is not None and ex.collided),
                "tipped": bool(ex is not None and ex.tipped),
                "time_to_goal_s": None if ex is None else ex.time_to_goal_s,
                "min_distance_m": None if ex is None else ex.min_distance_m,
                "replans": 0 if ex is None else ex.replans,
                "decisions": len(latencies),
                "latency_p95_s": float(np.percentile(latencies, 95)) if latencies else None,
                "latency_max_s": max(latencies) if latencies else None,
                "primitive_s": primitive_s,
                "plan_status": result.status,
                "plan_duration_s": plan_s,
                **_halving(ex),
                "checks": len(checks),
                "check_latency_max_s": max(checks) if checks else None,
                "physics": ex.decisions[-1].physics if ex is not None and ex.decisions else None,
            }
        )
    return rows


def _halving(ex) -> dict:
    """The first primitive's prediction error (m) and how many primitives later the error of
    the corrected prediction first fell to half of it (None: never, or not adapting)."""
    errors = [] if ex is None else [d.prediction_error_m for d in ex.decisions]
    errors = [e for e in errors if e is not None]
    if not errors:
        return {"first_error_m": None, "halving_primitives": None}
    later = [k for k, e in enumerate(errors) if e <= errors[0] / 2]
    return {"first_error_m": errors[0], "halving_primitives": later[0] if later else None}


def run_robustness(
    scenarios: Sequence[Path],
    executors: Sequence[str],
    disturbances: Sequence[str],
    draws: int,
    out_dir: Path,
    *,
    seed: int = 0,
    clearance_m: float = 0.0,
    adapts: Sequence[str] = ("none",),
    workers: int | None = None,
    executor: str = "local",
    address: str | None = None,
    on_done: Callable[[int, int], None] | None = None,
) -> list[dict]:
    """Run every cell not already on disk, then write the outputs; returns every row."""
    cells_dir = out_dir / "cells"
    cells_dir.mkdir(parents=True, exist_ok=True)
    from gaitplan.plan.disturbance import load_disturbance
    from gaitplan.plan.executors import get_executor

    # the model itself gives the same run every draw: one draw stands for all
    nominal = {d for d in disturbances if load_disturbance(d).is_nominal}
    cells = [
        Cell(str(Path(s).absolute()), e, d, 1 if d in nominal else draws, seed, clearance_m, a)
        for s in scenarios
        for e in executors
        for a in get_executor(e).runs_with(adapts)
        for d in disturbances
    ]
    rows_of: dict[Cell, list[dict]] = {}
    todo = []
    for cell in cells:
        path = cells_dir / f"{cell.key}.json"
        if path.exists():
            rows_of[cell] = load_json(path)["rows"]
        else:
            todo.append(cell)
    done = len(rows_of)
    if on_done is not None:
        on_done(done, len(cells))
    if todo:
        with make_pool(executor, workers, None, address) as pool:
            cell_of = {pool.submit(run_cell, cell): cell for cell in todo}
            while pool.n_pending:
                for result in pool.wait_any():
                    cell = cell_of[result.task_id]
                    if isinstance(result.error, WorkerLost):
                        raise result.error
                    rows = result.value()
                    write_json_atomic(
                        cells_dir / f"{cell.key}.json", {"cell": cell.__dict__, "rows": rows}
                    )
                    rows_of[cell] = rows
                    done += 1
                    if on_done is not None:
                        on_done(done, len(cells))
    rows = [row for cell in cells for row in rows_of[cell]]
    write_outputs(rows, out_dir, [Path(d).stem for d in disturbances])
    return rows


def write_outputs(rows: list[dict], out_dir: Path, levels: Sequence[str]) -> None:
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=COLUMNS, lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    write_atomic(out_dir / "results.csv", buffer.getvalue())
    write_atomic(out_dir / "table.md", markdown_table(rows))
    _plot(rows, out_dir / "success.png", levels)


def _groups(rows: list[dict], keys: tuple[str, ...]) -> dict[tuple, list[dict]]:
    out: dict[tuple, list[dict]] = {}
    for row in rows:
        out.setdefault(tuple(row[k] for k in keys), []).append(row)
    return out


def _rate(group: list[dict]) -> str:
    n, k = len(group), sum(bool(r["reached_goal"]) for r in group)
    lo, hi = wilson_interval(k, n)
    return f"{k}/{n} ({100 * k / n:.0f} %, 90 % CI {100 * lo:.0f}–{100 * hi:.0f})"


def markdown_table(rows: list[dict]) -> str:
    """Success per robot × executor × disturbance (with its Wilson interval), collisions, mean
    time to goal of the runs that reached it, and the runs' decision latency p95 as a share of
    a primitive (the median run's and the worst run's); then success per scenario."""
    lines = [
        "| robot | executor | disturbance | reached | collided | mean time to goal (s) "
        "| decision p95 / primitive (median run / worst run) |",
        "|---|---|---|---|---|---|---|",
    ]
    for (robot, executor, dist), group in _groups(
        rows, ("robot", "executor", "disturbance")
    ).items():
        times = [float(r["time_to_goal_s"]) for r in group if r["reached_goal"]]
        shares = [
            float(r["latency_p95_s"]) / float(r["primitive_s"])
            for r in group
            if r["latency_p95_s"] not in (None, "")
        ]
        collided = sum(bool(r["collided"]) for r in group)
        mean_time = f"{np.mean(times):.2f}" if times else "–"
        latency = (
            f"{100 * float(np.median(shares)):.0f} % / {100 * max(shares):.0f} %" if shares else "–"
        )
        lines.append(
            f"| {robot} | {executor} | {dist} | {_rate(group)} | {collided} | {mean_time} "
            f"| {latency} |"
        )
    lines += [
        "",
        "| scenario | executor | disturbance | reached | collided |",
        "|---|---|---|---|---|",
    ]
    for (sc, executor, dist), group in _groups(
        rows, ("scenario", "executor", "disturbance")
    ).items():
        lines.append(
            f"| {sc} | {executor} | {dist} | {_rate(group)} "
            f"| {sum(bool(r['collided']) for r in group)} |"
        )
    return "\n".join(lines) + "\n"


def _plot(rows: list[dict], path: Path, levels: Sequence[str]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    robots = sorted({r["robot"] for r in rows})
    width = max(4.5, 1.1 * len(levels) + 1.5)
    fig, axes = plt.subplots(1, len(robots), figsize=(width * len(robots), 4.0), squeeze=False)
    for ax, robot in zip(axes[0], robots):
        mine = [r for r in rows if r["robot"] == robot]
        executors = list(dict.fromkeys(r["executor"] for r in mine))
        for e_index, executor in enumerate(executors):
            shift = 0.06 * (e_index - (len(executors) - 1) / 2)  # bars side by side
            xs, ys, lo, hi = [], [], [], []
            for i, level in enumerate(levels):
                group = [r for r in mine if r["executor"] == executor and r["disturbance"] == level]
                if not group:
                    continue
                k, n = sum(bool(r["reached_goal"]) for r in group), len(group)
                a, b = wilson_interval(k, n)
                xs.append(i + shift)
                ys.append(k / n)
                lo.append(max(0.0, k / n - a))  # rounding may leave -1e-17
                hi.append(max(0.0, b - k / n))
            ax.errorbar(xs, ys, yerr=[lo, hi], marker="o", capsize=3, label=executor)
        ax.set_xticks(range(len(levels)), levels, rotation=20, ha="right")
        ax.set_ylim(-0.05, 1.05)
        ax.set_xlabel("disturbance")
        ax.set_ylabel("share of draws reaching the goal")
        ax.set_title(robot)
        ax.legend(fontsize=8)
    fig.suptitle("Success by executor and disturbance (bars: 90 % Wilson intervals)", fontsize=9)
    fig.tight_layout()
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=110)
    plt.close(fig)
    write_atomic(path, buffer.getvalue())
