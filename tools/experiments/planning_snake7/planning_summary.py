"""Tables of a `gaitplan benchmark` results.csv: per control set × planner × setting, and per goal.

    python -m tools.experiments.planning_snake7.planning_summary \
        tools/experiments/planning_snake7/results.csv [MORE.csv ...] [--table OUT/table.md] [--obstacle-nodes]

Prints the summary (runs, executed success, mean nodes expanded, physics propagations, wall
time per control set × planner × obstacles/free). `--table` also writes the per-goal table
(cell: executed success rate · mean nodes expanded · mean wall time) laid out as the benchmark's
own table.md, from the CSV alone: results.csv is the study's raw data (one row per run).
Several CSVs are read in order, a later run (same scenario, control set, planner and run)
replacing an earlier one: a re-run of some rows is its own CSV, the first one stays as made.
`--obstacle-nodes` prints, per library and informed A*, the mean nodes expanded over the
obstacle goals and the goals where each library expands fewer, and per planner the range and
median of the nodes expanded by the libraries' runs. `--per-run` prints every run's row
(scenario, control set, planner, status, reached, nodes expanded, physics propagations).
"""

from __future__ import annotations

import argparse
import collections
import csv
import statistics
from pathlib import Path

from gaitplan.bench.report import goal_table as goal_table_of


def read_results(path: Path) -> list[dict]:
    with Path(path).open(newline="") as f:
        return list(csv.DictReader(f))


def merged_results(paths: list[Path]) -> list[dict]:
    """The rows of every CSV in order; a later row replaces an earlier one with the same key."""
    rows: dict[tuple, dict] = {}
    for path in paths:
        for r in read_results(path):
            rows[(r["scenario"], r["control_set"], r["planner"], r["run"])] = r
    return list(rows.values())


def summary(rows: list[dict]) -> str:
    groups = collections.defaultdict(list)
    for r in rows:
        groups[(r["control_set"], r["planner"], r["scenario"].startswith("free"))].append(r)
    lines = [
        "| control set | planner | setting | runs | executed success | mean nodes expanded | mean physics propagations | mean wall s |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for (control, planner, free), rs in sorted(groups.items()):
        success = sum(r["reached_goal"] == "True" for r in rs)
        nodes = [int(r["nodes_expanded"]) for r in rs if r["nodes_expanded"]]
        props = [int(r["physics_propagations"]) for r in rs if r["physics_propagations"]]
        wall = [float(r["wall_time_s"]) for r in rs]
        lines.append(
            f"| {control} | {planner} | {'free' if free else 'obstacles'} | {len(rs)} | {success}/{len(rs)} | "
            f"{statistics.mean(nodes):.0f} | {statistics.mean(props):.0f} | {statistics.mean(wall):.1f} |"
        )
    return "\n".join(lines)


def goal_table(rows: list[dict]) -> str:
    """The benchmark's table.md, from the CSV's rows."""
    runs = (
        (
            r["control_set"],
            r["planner"],
            r["scenario"],
            r["reached_goal"] == "True",
            int(r["nodes_expanded"]) if r["nodes_expanded"] != "" else None,
            int(r["physics_propagations"]) if r["physics_propagations"] != "" else None,
            float(r["wall_time_s"]),
        )
        for r in rows
    )
    return goal_table_of(runs) + "\n"


def obstacle_nodes(rows: list[dict], planner: str = "astar") -> str:
    """Mean nodes expanded per library over the obstacle goals, and per-goal wins."""
    nodes = collections.defaultdict(dict)
    for r in rows:
        if r["planner"] == planner and not r["scenario"].startswith("free") and r["nodes_expanded"]:
            nodes[r["control_set"]][r["scenario"]] = int(r["nodes_expanded"])
    sets = sorted(nodes)
    lines = [f"{planner}, obstacle goals, nodes expanded:"]
    for s in sets:
        lines.append(f"  {s}: mean {statistics.mean(nodes[s].values()):.1f} over {len(nodes[s])}")
    if len(sets) == 2:
        a, b = sets
        goals = sorted(set(nodes[a]) & set(nodes[b]))
        lines.append(
            f"  fewer with {a}: {sum(nodes[a][g] < nodes[b][g] for g in goals)}, "
            f"fewer with {b}: {sum(nodes[b][g] < nodes[a][g] for g in goals)}, "
            f"equal: {sum(nodes[a][g] == nodes[b][g] for g in goals)} of {len(goals)} goals"
        )
    return "\n".join(lines)


def library_nodes(rows: list[dict]) -> str:
    """Range and median of the nodes expanded by the libraries' runs (not the random sets),
    per planner and over all planners."""
    by_planner = collections.defaultdict(list)
    for r in rows:
        if r["control_set"].startswith("random") or not r["nodes_expanded"]:
            continue
        by_planner[r["planner"]].append(int(r["nodes_expanded"]))
    by_planner["all"] = [n for nodes in list(by_planner.values()) for n in nodes]
    return "\n".join(
        f"libraries, {planner}: nodes expanded {min(n)}-{max(n)}, median {statistics.median(n):g}"
        f" over {len(n)} runs"
        for planner, n in sorted(by_planner.items())
    )


def per_run(rows: list[dict]) -> str:
    """One line per run, sorted by control set, planner and scenario."""
    lines = ["| scenario | control set | planner | status | reached | nodes | propagations |"]
    lines.append("|---|---|---|---|---|---|---|")
    for r in sorted(rows, key=lambda r: (r["control_set"], r["planner"], r["scenario"], r["run"])):
        lines.append(
            f"| {r['scenario']} | {r['control_set']} | {r['planner']} | {r['status']} "
            f"| {r['reached_goal']} | {r['nodes_expanded']} | {r['physics_propagations']} |"
        )
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "results", type=Path, nargs="+", help="`gaitplan benchmark` results.csv files, in order"
    )
    parser.add_argument("--table", type=Path, help="write the per-goal table here")
    parser.add_argument("--obstacle-nodes", action="store_true")
    parser.add_argument("--per-run", action="store_true", help="print every run's row")
    args = parser.parse_args()
    rows = merged_results(args.results)
    print(summary(rows))
    if args.table:
        args.table.write_text(goal_table(rows))
        print(f"wrote {args.table}")
    if args.obstacle_nodes:
        print(obstacle_nodes(rows))
        print(library_nodes(rows))
    if args.per_run:
        print(per_run(rows))


if __name__ == "__main__":
    main()
