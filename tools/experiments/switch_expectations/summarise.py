"""Median and 90th-percentile expectation errors from results.csv, as markdown tables.

python tools/experiments/switch_expectations/summarise.py [results.csv] > summary.md
python tools/experiments/switch_expectations/summarise.py --effort [runs.txt]

`--effort` reads run.py's printout instead: per suite and search, the searches solved and the
sums of expansions, physics propagations and gaits in the plans, the median planning wall
time, and the scenarios where the pairwise search propagates fewer / more than the steady one.
"""

from __future__ import annotations

import csv
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
KINDS = ("switch", "same", "root")


def _cell(values: list[float]) -> str:
    if not values:
        return "–"
    return f"{np.median(values):.3f} / {np.percentile(values, 90):.3f}"


def table(rows: list[dict], title: str) -> list[str]:
    lines = [
        f"### {title}",
        "",
        "| edges | n | steady position m | pairwise position m | steady heading rad | pairwise heading rad |",
        "|---|---|---|---|---|---|",
    ]
    for kind in KINDS:
        sel = [r for r in rows if r["kind"] == kind]
        cells = [
            _cell([float(r[f"{e}_{q}"]) for r in sel])
            for q in ("position_error_m", "heading_error_rad")
            for e in ("steady", "pairwise")
        ]
        lines.append(f"| {kind} | {len(sel)} | " + " | ".join(cells) + " |")
    return lines + [""]


def effort(path: Path) -> list[str]:
    """The search-effort table and the per-scenario propagation comparison of runs.txt."""
    runs = {}  # (scenario, search) -> (status, expansions, propagations, wall s, gaits)
    for line in path.read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        scenario, search, status, expansions, propagations, wall, gaits = line.split()
        runs[scenario, search] = (
            status,
            int(expansions),
            int(propagations),
            float(wall),
            int(gaits),
        )
    suites = {
        "16 shipped goals": [s for s, _ in runs if "/hard/" not in s],
        f"hard suite ({sum('/hard/' in s for s, q in runs if q == 'steady')})": [
            s for s, _ in runs if "/hard/" in s
        ],
    }
    lines = [
        "| suite | search | solved | expansions | propagations | gaits in the plans | median wall s |",
        "|---|---|---|---|---|---|---|",
    ]
    for suite, scenarios in suites.items():
        for search in ("pairwise", "steady"):
            rs = [runs[s, q] for s, q in runs if q == search and s in scenarios]
            lines.append(
                f"| {suite} | {search} | {sum(r[0] == 'solved' for r in rs)}/{len(rs)} "
                f"| {sum(r[1] for r in rs)} | {sum(r[2] for r in rs)} | {sum(r[4] for r in rs)} "
                f"| {np.median([r[3] for r in rs]):g} |"
            )
    lines.append("")
    for suite, scenarios in suites.items():
        names = sorted({s for s in scenarios})
        fewer = [s for s in names if runs[s, "pairwise"][2] < runs[s, "steady"][2]]
        more = [s for s in names if runs[s, "pairwise"][2] > runs[s, "steady"][2]]
        lines.append(f"{suite}: pairwise propagates fewer on {len(fewer)} of {len(names)}, "
                     f"more on {len(more)}:")  # fmt: skip
        for s in more:
            lines.append(f"  {s}: {runs[s, 'pairwise'][2]} vs {runs[s, 'steady'][2]}")
    return lines


def main() -> None:
    if len(sys.argv) > 1 and sys.argv[1] == "--effort":
        path = Path(sys.argv[2]) if len(sys.argv) > 2 else HERE / "runs.txt"
        print("\n".join(effort(path)))
        return
    path = Path(sys.argv[1]) if len(sys.argv) > 1 else HERE / "results.csv"
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    out = ["# Expected vs simulated child poses (median / 90th percentile)", ""]
    out += table(rows, "all validated edges (both searches)")
    for search in ("pairwise", "steady"):
        out += table([r for r in rows if r["search"] == search], f"edges of the {search} search")
    hard = [r for r in rows if r["scenario"].startswith("hard/")]
    out += table(hard, "hard suite only (both searches)")
    shipped = [r for r in rows if not r["scenario"].startswith("hard/")]
    out += table(shipped, "16 shipped goals only (both searches)")
    print("\n".join(out))


if __name__ == "__main__":
    main()
