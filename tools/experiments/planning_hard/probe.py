"""Informed A* (grid heuristic) on scenario files at one time limit and weight, one line each.

    python tools/experiments/planning_hard/probe.py TIME_LIMIT_S[,WEIGHT] SCENARIO...

Prints: path, status, expansions, propagations, planning wall s, gaits in the plan,
(reached_goal, collided) of the MuJoCo execution. The weight study in README.md used it.
"""

from __future__ import annotations

import sys

import gaitplan


def main() -> None:
    limit, _, weight = sys.argv[1].partition(",")
    for path in sys.argv[2:]:
        r = gaitplan.solve(
            path,
            planner="astar",
            time_limit_s=float(limit),
            heuristic="grid",
            heuristic_weight=float(weight) if weight else None,
        ).result
        executed = r.executed and (r.executed.reached_goal, r.executed.collided)
        print(path, r.status, r.nodes_expanded, r.physics_propagations,
              round(r.wall_time_s, 2), len(r.plan), executed, flush=True)  # fmt: skip


if __name__ == "__main__":
    main()
