"""Aggregate a `gaitplan benchmark` results.csv per control set × planner × setting.

python tools/planning_summary.py tools/results/planning-snake7/results.csv
"""

from __future__ import annotations

import collections
import csv
import statistics
import sys


def main(path: str) -> None:
    rows = list(csv.DictReader(open(path)))
    groups = collections.defaultdict(list)
    for r in rows:
        groups[(r["control_set"], r["planner"], r["scenario"].startswith("free"))].append(r)
    print(
        "| control set | planner | setting | runs | executed success | mean nodes expanded | mean physics propagations | mean wall s |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for (control, planner, free), rs in sorted(groups.items()):
        success = sum(r["reached_goal"] == "True" for r in rs)
        nodes = [int(r["nodes_expanded"]) for r in rs if r["nodes_expanded"]]
        props = [int(r["physics_propagations"]) for r in rs if r["physics_propagations"]]
        wall = [float(r["wall_time_s"]) for r in rs]
        print(
            f"| {control} | {planner} | {'free' if free else 'obstacles'} | {len(rs)} | {success}/{len(rs)} | "
            f"{statistics.mean(nodes):.0f} | {statistics.mean(props):.0f} | {statistics.mean(wall):.1f} |"
        )


if __name__ == "__main__":
    main(sys.argv[1])
