"""When does each method of a comparison find its first in-bin gait, and what does it do after?

    python tools/first_hits.py tools/results/compare-superball [--budget N]

Reads the run stores (`runs/METHOD-tK/run.sqlite`, made by `gaitplan compare`; not committed)
and prints, per method: in how many trials some gait landed in a bin within the budget, the
median evaluation index of that first in-bin gait (unfound counts as the budget), the stable
share of the evaluations before it (every method samples about uniformly until then) and the
in-bin share of the evaluations after it (how well the method exploits what it found).
"""

from __future__ import annotations

import argparse
import re
import sqlite3
from pathlib import Path

import numpy as np

PAIR = re.compile(r"^(?P<method>.+)-t(?P<trial>\d+)$")


def read_run(store: Path, budget: int) -> list[tuple[int, int, int | None]]:
    """(eval_index, stable, bin) of the run's first `budget` asks, in ask order."""
    with sqlite3.connect(f"file:{store}?mode=ro", uri=True) as db:
        return db.execute(
            "SELECT eval_index, stable, bin FROM evaluations WHERE eval_index < ? "
            "ORDER BY eval_index",
            (budget,),
        ).fetchall()


def summarise(runs: list[list[tuple[int, int, int | None]]], budget: int) -> dict:
    firsts, before, after = [], [], []
    for run in runs:
        hits = [i for i, _, b in run if b is not None]
        first = hits[0] if hits else budget
        firsts.append(first)
        before += [stable for i, stable, _ in run if i < first]
        after += [b is not None for i, _, b in run if i > first]
    return {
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
    budget = args.budget or max(len(read_run(s, 10**9)) for s in stores)
    print(f"{args.experiment}, first {budget} evaluations per run\n")
    print(
        "| method | trials with an in-bin gait | median evaluation of the first | "
        "stable before it | in a bin after it |"
    )
    print("|---|---|---|---|---|")
    for method, paths in by_method.items():
        s = summarise([read_run(p, budget) for p in paths], budget)
        print(
            f"| {method} | {s['found']} of {s['trials']} | {s['median_first']:.0f} | "
            f"{s['stable_before']:.2%} | {s['in_bin_after']:.1%} |"
        )


if __name__ == "__main__":
    main()
