"""Heuristic weight study for the A* planners (why `--heuristic-weight` defaults to 1.5).

    python -m tools.experiments.astar_weight.astar_weight --library libraries/snake7_boknn.json --out tools/experiments/astar_weight

For every scenario, planner (astar, astar-plain) and weight w in f = g + w·h: status, nodes
expanded, physics propagations, wall time, plan length. Writes results.csv and prints the
means per planner × weight; `--report` prints those means from an existing results.csv.
"""

from __future__ import annotations

import argparse
import csv
import glob
import statistics
from collections import defaultdict
from pathlib import Path

import gaitplan


def means_table(rows: list[dict]) -> str:
    """Means over the scenarios per planner × weight (the README's table)."""
    groups = defaultdict(list)
    for r in rows:
        groups[(r["planner"], float(r["weight"]))].append(r)
    lines = [
        "| planner | weight | reached | mean nodes expanded | mean physics propagations "
        "| mean wall s | mean plan gaits |",
        "|---|---|---|---|---|---|---|",
    ]
    for (planner, w), rs in sorted(groups.items()):
        reached = sum(str(r["reached_goal"]) == "True" for r in rs)

        def mean(key: str, rs=rs) -> float:
            return statistics.mean(float(r[key]) for r in rs)

        lines.append(
            f"| {planner} | {w} | {reached}/{len(rs)} | {mean('nodes_expanded'):.1f} | "
            f"{mean('physics_propagations'):.1f} | {mean('wall_time_s'):.2f} | {mean('plan_gaits'):.2f} |"
        )
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--library", default=None)
    parser.add_argument(
        "--scenarios",
        nargs="*",
        default=sorted(glob.glob("scenarios/goal*.yaml"))
        + sorted(glob.glob("scenarios/free/goal*.yaml")),
    )
    parser.add_argument("--weights", default="1.0,1.5,2.0")
    parser.add_argument("--time-limit", type=float, default=300.0)
    parser.add_argument("--out", default="tools/experiments/astar_weight")
    parser.add_argument("--report", action="store_true", help="print OUT/results.csv's means")
    args = parser.parse_args()
    out = Path(args.out)
    if args.report:
        with (out / "results.csv").open(newline="") as f:
            print(means_table(list(csv.DictReader(f))))
        return
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for path in args.scenarios:
        scenario = gaitplan.load_scenario(path)
        for planner in ("astar", "astar-plain"):
            for w in (float(x) for x in args.weights.split(",")):
                r = gaitplan.solve(
                    path, library=args.library, planner=planner, time_limit_s=args.time_limit,
                    heuristic_weight=w,
                ).result  # fmt: skip
                row = {
                    "scenario": scenario.name, "planner": planner, "weight": w, "status": r.status,
                    "reached_goal": r.reached_goal, "nodes_expanded": r.nodes_expanded,
                    "physics_propagations": r.physics_propagations, "wall_time_s": round(r.wall_time_s, 2),
                    "plan_gaits": len(r.plan),
                }  # fmt: skip
                rows.append(row)
                print(" ".join(f"{k}={v}" for k, v in row.items()), flush=True)
    with (out / "results.csv").open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    print(means_table(rows))


if __name__ == "__main__":
    main()
