"""The study's prediction-error table from the robots' results.csv (markdown on stdout).

    python tools/experiments/adaptation/errors.py

Per robot × damage: the median over the `replan` runs (no adaptation) of the first primitive's
prediction error against its simulation (`first_error_m`), then per closed-loop executor how
many runs' corrected prediction error fell to half of that within the run, with the median
number of primitives until it did (`halving_primitives`).
"""

from __future__ import annotations

import csv
import statistics
from pathlib import Path

HERE = Path(__file__).parent
ROBOTS = ("snake7", "ant", "hexapod")


def main() -> None:
    for robot in ROBOTS:
        rows = list(csv.DictReader(open(HERE / robot / "results.csv")))
        executors = sorted({r["executor"] for r in rows if r["executor"].startswith("replan")})
        damages = list(dict.fromkeys(r["disturbance"] for r in rows))
        print(f"\n{robot}\n")
        print("| damage | first error (m) | " + " | ".join(executors) + " |")
        print("|---|---|" + "---|" * len(executors))
        for damage in damages:
            firsts = [
                float(r["first_error_m"])
                for r in rows
                if r["disturbance"] == damage and r["executor"] == "replan" and r["first_error_m"]
            ]
            cells = []
            for executor in executors:
                runs = [r for r in rows if r["disturbance"] == damage and r["executor"] == executor]
                halved = [int(r["halving_primitives"]) for r in runs if r["halving_primitives"]]
                median = f" ({statistics.median(halved):g})" if halved else ""
                cells.append(f"{len(halved)}/{len(runs)}{median}")
            first = f"{statistics.median(firsts):.2f}" if firsts else "–"
            print(f"| {damage} | {first} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
