"""OMPL planners on the eight obstacle goals: does the executed plan reach the goal?

    python tools/bench_ompl.py [--planners rrt kpiece est sst] [--time-limit 300]
        [--other-time-limit S] [--propagation physics] [--library PATH] [--scenarios ...]

One row per planner x goal as it finishes: planner status, executed success (reached the goal in
MuJoCo without collision), tree vertices, propagations, plan duration, wall time. Then a
summary per planner. `--other-time-limit` caps every planner but rrt (sst always uses its whole
limit: it is anytime). Runs one solve at a time; the OMPL seed is process-global and set once,
so only the first solve of the process is seeded exactly (see gaitplan.plan.ompl.space.seed_ompl).
"""

from __future__ import annotations

import argparse
import glob
import json
import sys

import gaitplan


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--planners", nargs="*", default=["rrt", "kpiece", "est", "sst"])
    parser.add_argument("--time-limit", type=float, default=300.0)
    parser.add_argument("--other-time-limit", type=float, default=None)
    parser.add_argument("--propagation", default="physics")
    parser.add_argument("--library", default=None)
    parser.add_argument("--scenarios", nargs="*", default=sorted(glob.glob("scenarios/goal*.yaml")))
    parser.add_argument("--jsonl", default=None, help="Also append one JSON object per run here.")
    args = parser.parse_args()
    print(
        f"{'planner':<7} {'goal':<6} {'status':<8} {'executed':<9} {'vertices':>8} "
        f"{'propagations':>12} {'plan_s':>6} {'wall_s':>7}",
        flush=True,
    )
    summary: dict[str, list] = {}
    for planner in args.planners:
        limit = args.time_limit
        if planner != "rrt" and args.other_time_limit is not None:
            limit = args.other_time_limit
        for path in args.scenarios:
            r = gaitplan.solve(
                path, library=args.library, planner=planner, time_limit_s=limit,
                propagation=args.propagation,
            ).result  # fmt: skip
            ok = r.reached_goal and not r.executed.collided
            plan_s = sum(d for _, d in r.plan)
            summary.setdefault(planner, []).append((ok, r.wall_time_s))
            print(
                f"{planner:<7} {r.scenario:<6} {r.status:<8} {('yes' if ok else 'no'):<9} "
                f"{r.nodes_expanded:>8} {r.physics_propagations:>12} {plan_s:>6.0f} "
                f"{r.wall_time_s:>7.1f}",
                flush=True,
            )
            if args.jsonl:
                row = {k: v for k, v in r.to_dict().items() if k != "executed"}
                row["time_limit_s"] = limit
                row["executed_ok"] = ok
                with open(args.jsonl, "a") as fh:
                    fh.write(json.dumps(row) + "\n")
    for planner, rows in summary.items():
        reached = sum(ok for ok, _ in rows)
        total = sum(w for _, w in rows)
        print(f"{planner}: reached {reached}/{len(rows)}, total wall {total:.0f} s")
    sys.stdout.flush()


if __name__ == "__main__":
    main()
