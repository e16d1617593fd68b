"""Ray scaling of gait evaluations: tasks/s and efficiency at 1 and 2 workers, per-task overhead,
and a projection of a 10 × 5 comparison's wall time on 8, 64 and 512 cores.

Run against a running Ray cluster (see README.md "Cluster"):

    python tools/experiments/ray_scaling/scaling.py --address 127.0.0.1:6379 --tasks 24 \
        --out tools/experiments/ray_scaling/results.json

Per robot: `tasks` evaluations of uniform random gaits (fixed seed) on a `RayPool` of W workers
(W = 1, 2), after one warm-up call per worker (the evaluator's set-up is not a task's cost); the
per-task overhead is the wall time of a no-op call on one worker. Model of the projection: a
comparison of P = trials × methods pairs × B evaluations each on C cores runs min(P, C) pairs at
once, each on C // min(P, C) workers at efficiency e (measured at 2 workers):
wall = ceil(P / min(P, C)) × B × (t_eval + t_overhead) / (workers_per_pair × e), t_eval measured
on one worker. It ignores the asynchronous builders' model-fitting time in the driver.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import time
from pathlib import Path

from gaitplan.evaluate import EvaluatorFactory
from gaitplan.evaluate.sampling import sample_plan
from gaitplan.robots import get_robot
from gaitplan.workers import RayPool


def _evaluate(evaluator, params, seed):
    return evaluator.evaluate(params, seed=int(seed)).forward_velocity_m_s


def _noop(evaluator):
    return None


def _throughput(robot: str, workers: int, tasks: int, address: str) -> float:
    """Evaluations per second on `workers` Ray workers (after a warm-up call each)."""
    spec = get_robot(robot)
    params, seeds = sample_plan(spec, tasks, seed=0)
    with RayPool(workers, EvaluatorFactory(robot), address) as pool:
        for _ in range(workers):
            pool.submit(_noop)
        while pool.n_pending:
            pool.wait_any()
        t0 = time.perf_counter()
        for p, s in zip(params, seeds):
            pool.submit(_evaluate, p, s)
        while pool.n_pending:
            for r in pool.wait_any():
                r.value()
        return tasks / (time.perf_counter() - t0)


def _overhead_s(address: str, calls: int = 200) -> float:
    with RayPool(1, None, address) as pool:
        pool.submit(_noop)
        pool.wait_any()
        t0 = time.perf_counter()
        for _ in range(calls):
            pool.submit(_noop)
            pool.wait_any()
        return (time.perf_counter() - t0) / calls


def projection_s(t_eval_s, overhead_s, efficiency, cores, pairs=50, budget=3000) -> float:
    concurrent = min(pairs, cores)
    per_pair = cores // concurrent
    rounds = math.ceil(pairs / concurrent)
    return rounds * budget * (t_eval_s + overhead_s) / (per_pair * efficiency)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--address", required=True)
    ap.add_argument("--tasks", type=int, default=24)
    ap.add_argument("--budget", type=int, default=3000, help="Evaluations per pair (projection).")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    load = os.getloadavg()
    result = {
        "command": "python tools/experiments/ray_scaling/scaling.py "
        f"--address {a.address} --tasks {a.tasks} --out {a.out}",
        "uptime_before": subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip(),
        "loadavg_before": load,
        "overhead_s": _overhead_s(a.address),
        "robots": {},
    }
    for robot in ("snake7", "superball"):
        rate1 = _throughput(robot, 1, a.tasks, a.address)
        rate2 = _throughput(robot, 2, a.tasks, a.address)
        efficiency = rate2 / rate1 / 2
        t_eval = 1 / rate1 - result["overhead_s"]
        result["robots"][robot] = {
            "tasks_per_s_1": rate1,
            "tasks_per_s_2": rate2,
            "efficiency_2": efficiency,
            "projection_10x5_h": {
                str(c): projection_s(
                    t_eval, result["overhead_s"], min(efficiency, 1.0), c, 50, a.budget
                )
                / 3600
                for c in (8, 64, 512)
            },  # fmt: skip
        }
    result["loadavg_after"] = os.getloadavg()
    Path(a.out).write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
