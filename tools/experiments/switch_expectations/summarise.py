"""Median and 90th-percentile expectation errors from results.csv, as markdown tables.

python tools/experiments/switch_expectations/summarise.py [results.csv] > summary.md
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


def main() -> None:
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
