"""When does each method of a comparison find its first in-bin gait, and what does it do after?

    python -m tools.experiments.compare_superball.first_hits tools/experiments/compare_superball [--budget N] [--fast V]

Reads the run stores (`runs/METHOD-tK/run.sqlite`, made by `gaitplan compare`; not committed)
and prints, per method: in how many trials some gait landed in a bin within the budget, the
median evaluation index of that first in-bin gait (unfound counts as the budget), the stable
share of the evaluations before it (every method samples about uniformly until then), the
in-bin share of the evaluations after it (how well the method exploits what it found), the
share of evaluations with some parameter exactly at a bound of the robot's box (clipped
proposals), and in how many trials an in-bin gait reached `--fast` m/s.
"""

from __future__ import annotations

import argparse
import json
import re
import sqlite3
from pathlib import Path

import numpy as np

from gaitplan.robots import get_robot

PAIR = re.compile(r"^(?P<method>.+)-t(?P<trial>\d+)$")


def read_run(store: Path, budget: int) -> list[tuple[int, int, int | None, float, list]]:
    """(eval_index, stable, bin, forward velocity m/s, params) of the run's first `budget` asks,
    in ask order."""
    with sqlite3.connect(f"file:{store}?mode=ro", uri=True) as db:
        rows = db.execute(
            "SELECT eval_index, stable, bin, forward_velocity_m_s, params FROM evaluations "
            "WHERE eval_index < ? ORDER BY eval_index",
            (budget,),
        ).fetchall()
    return [(i, stable, b, v, json.loads(params)) for i, stable, b, v, params in rows]


def robot_of(store: Path) -> str:
    with sqlite3.connect(f"file:{store}?mode=ro", uri=True) as db:
        (value,) = db.execute("SELECT value FROM meta WHERE key = 'robot'").fetchone()
    return json.loads(value)


def summarise(runs: list[list[tuple]], budget: int, spec, fast_m_s: float) -> dict:
    low = np.array([p.low for p in spec.params])
    high = np.array([p.high for p in spec.params])
    firsts, before, after, on_face, fast = [], [], [], [], 0
    for run in runs:
        params = np.array([r[4] for r in run])
        on_face += np.any(np.isclose(params, low) | np.isclose(params, high), axis=1).tolist()
        fast += any(b is not None and v >= fast_m_s for _, _, b, v, _ in run)
        hits = [i for i, _, b, _, _ in run if b is not None]
        first = hits[0] if hits else budget
        firsts.append(first)
        before += [stable for i, stable, _, _, _ in run if i < first]
        after += [b is not None for i, _, b, _, _ in run if i > first]
    return {
        "on_face": float(np.mean(on_face)),
        "fast": fast,
        "trials": len(runs),
        "found": sum(f < budget for f in firsts),
        "median_first": float(np.median(firsts)),
        "stable_before": float(np.mean(before)) if before else float("nan"),
        "in_bin_after": float(np.mean(after)) if after else float("nan"),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("experiment", type=Path, help="a `gaitplan compare` --out directory")
    parser.add_argument("--budget", type=int, default=None, help="default: the longest run")
    parser.add_argument("--fast", type=float, default=0.45, help="m/s (default 0.45)")
    args = parser.parse_args()
    stores = sorted((args.experiment / "runs").glob("*/run.sqlite"))
    if not stores:
        raise SystemExit(f"{args.experiment}/runs: no run.sqlite stores (run gaitplan compare)")
    by_method: dict[str, list[Path]] = {}
    for store in stores:
        match = PAIR.match(store.parent.name)
        if match is None:
            raise SystemExit(f"{store.parent}: expected a run directory named METHOD-tTRIAL")
        by_method.setdefault(match["method"], []).append(store)
    spec = get_robot(robot_of(stores[0]))
    runs = {m: [read_run(p, args.budget or 10**9) for p in paths] for m, paths in by_method.items()}
    budget = args.budget or max(len(run) for method_runs in runs.values() for run in method_runs)
    print(f"{args.experiment} ({spec.name}), first {budget} evaluations per run\n")
    print(
        "| method | trials with an in-bin gait | median evaluation of the first | "
        "stable before it | in a bin after it | evaluations on a box face | "
        f"trials with an in-bin gait >= {args.fast} m/s |"
    )
    print("|---|---|---|---|---|---|---|")
    for method, method_runs in runs.items():
        s = summarise(method_runs, budget, spec, args.fast)
        print(
            f"| {method} | {s['found']} of {s['trials']} | {s['median_first']:.0f} | "
            f"{s['stable_before']:.2%} | {s['in_bin_after']:.1%} | {s['on_face']:.0%} | "
            f"{s['fast']} of {s['trials']} |"
        )


if __name__ == "__main__":
    main()
