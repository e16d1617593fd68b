"""First in-bin gaits and first fast bins of SUPERball runs, from the committed series alone.

    python -m tools.experiments.compare_qd.series_hits DIR [MORE_DIRS] [--budget N] [--fast V] [--methods a,b]

The run stores that `compare_superball.first_hits` and `superball_families` read are not
committed; the series (`runs/METHOD-tK/best_per_bin.csv`: every bin's best velocity every 25
evaluations) are. From them, per run: the first row (evaluations done, a multiple of 25) with
some bin filled, and the first row with some bin's best at `--fast` m/s or more (default 0.45:
37 of the 38 library gaits of 0.45 m/s or more in `../compare_superball/` are fast-family
gaits by their parameters, and the 38th nearly is; the best slow-family gait there is 0.41 m/s),
so a run with such a bin has reached the fast family; a run without one may still hold slower
fast-family gaits (they start at 0.18 m/s). Per method: trials with an in-bin gait by the
budget, the median of those first rows (a trial without counts as the budget), and the trials
with a fast bin, with the rows of its first in-bin gait and of its first fast bin.
"""

from __future__ import annotations

import argparse
import csv
import statistics
from pathlib import Path

FAST_M_S = 0.45


def first_rows(series: Path, budget: int, fast_m_s: float) -> tuple[int | None, int | None]:
    """(first row with a bin filled, first row with a bin at >= fast_m_s), as evaluations done
    (None: not within `budget`)."""
    first_in_bin = first_fast = None
    with series.open(newline="") as f:
        for row in csv.DictReader(f):
            n = int(row["evaluations"])
            if n > budget:
                break
            best = [float(v) for k, v in row.items() if k.startswith("bin_") and v]
            if best and first_in_bin is None:
                first_in_bin = n
            if best and max(best) >= fast_m_s and first_fast is None:
                first_fast = n
    return first_in_bin, first_fast


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dirs", type=Path, nargs="+", help="`gaitplan compare` output folders")
    parser.add_argument("--budget", type=int, default=1000)
    parser.add_argument("--fast", type=float, default=FAST_M_S, help="m/s")
    parser.add_argument("--methods", default="", help="comma-separated (default: all)")
    args = parser.parse_args()
    wanted = [m for m in args.methods.split(",") if m]
    runs: dict[str, list[tuple[int, int | None, int | None]]] = {}
    for d in args.dirs:
        for series in sorted((d / "runs").glob("*-t*/best_per_bin.csv")):
            method, trial = series.parent.name.rsplit("-t", 1)
            if wanted and method not in wanted:
                continue
            runs.setdefault(method, []).append(
                (int(trial), *first_rows(series, args.budget, args.fast))
            )
    print(
        f"| method | trials with an in-bin gait by {args.budget} | median first (25-evaluation "
        f"rows) | trials with a bin at >= {args.fast} m/s | trial: first in-bin row -> first "
        "fast row |"
    )
    print("|---|---|---|---|---|")
    for method in wanted or sorted(runs):
        rs = sorted(runs.get(method, []))
        found = [r for r in rs if r[1] is not None]
        median = statistics.median(r[1] if r[1] is not None else args.budget for r in rs)
        fast = [f"{t}: {i} -> {f}" for t, i, f in rs if f is not None]
        print(
            f"| {method} | {len(found)} of {len(rs)} | {median:g} | {len(fast)} of {len(rs)} "
            f"| {', '.join(fast) or '–'} |"
        )


if __name__ == "__main__":
    main()
