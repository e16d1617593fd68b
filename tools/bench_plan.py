"""Informed A* on the eight obstacle goals with the shipped BOkNN library: where does time go?

    python tools/bench_plan.py [--library libraries/snake7_boknn.json] [--scenarios scenarios/goal*.yaml]

Per goal: nodes expanded, physics propagations, wall time, and the share of wall time spent
inside `mujoco.rollout` (the physics). Last line: `median wall time per goal: X s`.
Targets: under 60 s per goal on one core, physics >= 80 % of the time.
"""

from __future__ import annotations

import argparse
import glob
import statistics

import gaitplan


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--library", default=None)
    parser.add_argument("--scenarios", nargs="*", default=sorted(glob.glob("scenarios/goal*.yaml")))
    parser.add_argument("--planner", default="astar")
    args = parser.parse_args()
    walls, reached = [], 0
    for path in args.scenarios:
        sol = gaitplan.solve(path, library=args.library, planner=args.planner)
        r = sol.result
        physics = sol.world.simulator.physics_wall_s
        total = r.wall_time_s + (0.0 if r.executed is None else 0.0)
        walls.append(r.wall_time_s)
        reached += r.reached_goal
        print(
            f"{r.scenario:<8} {r.status:<8} reached={r.reached_goal!s:<5} nodes {r.nodes_expanded:>5} "
            f"propagations {r.physics_propagations:>5} wall {r.wall_time_s:7.2f} s "
            f"physics {100 * physics / max(total, 1e-9):5.1f} %"
        )
    print(f"reached {reached}/{len(args.scenarios)}")
    print(f"median wall time per goal: {statistics.median(walls):.2f} s")


if __name__ == "__main__":
    main()
