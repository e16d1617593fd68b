"""Where do expected child poses land, steady vs pairwise? One row per validated A* edge.

    python tools/experiments/switch_expectations/run.py OUT.csv TIME_LIMIT_S SCENARIO...

For every scenario (its own library, which must have a switch table) the informed A* (default
grid heuristic and weight) runs twice: `pairwise` (the switch table in use, the default) and
`steady` (the same library without its table). Every edge the search simulated and found valid
is logged with its parent's gait and its own, the pose the steady expectation and the pair
expectation put the child at (both composed onto the parent's simulated pose), and the pose the
physics gave: position error (m) and heading error (rad, wrapped) of each. An edge out of the
root (`kind` root) has no previous gait: both expectations are the steady one.
"""

from __future__ import annotations

import csv
import dataclasses
import math
import sys
from pathlib import Path

from gaitplan.geometry import wrap_angle
from gaitplan.plan import PlanningProblem, SolveRequest, load_problem, solve
from gaitplan.plan.controls import require_switches

COLUMNS = (
    "scenario", "search", "status", "parent_gait", "gait", "kind",
    "steady_position_error_m", "steady_heading_error_rad",
    "pairwise_position_error_m", "pairwise_heading_error_rad",
)  # fmt: skip


def edges(scenario_path: str, time_limit_s: float) -> list[list]:
    name = str(Path(scenario_path).with_suffix("")).removeprefix("scenarios/")
    problem = load_problem(scenario_path)
    controls = problem.controls
    require_switches(controls)
    rows = []
    for search, used in (
        ("pairwise", controls),
        ("steady", dataclasses.replace(controls, switch=None)),
    ):
        used_problem = PlanningProblem.of(problem.scenario, used)
        request = SolveRequest.of(used_problem, planner="astar", time_limit_s=time_limit_s)
        solution = solve(used_problem, request)
        nodes = solution.tree.nodes
        for node in nodes[1:]:
            if not node.validated:
                continue
            parent = nodes[node.parent]
            control = controls.controls[node.control]
            kind = (
                "root" if parent.control is None
                else "same" if parent.control == node.control
                else "switch"
            )  # fmt: skip
            errors = []
            for after in (None, parent.control):
                expected = parent.pose.compose(controls.expected_delta(control, after))
                errors += [
                    round(math.hypot(expected.x - node.pose.x, expected.y - node.pose.y), 5),
                    round(abs(wrap_angle(expected.theta - node.pose.theta)), 5),
                ]
            parent_gait = "" if parent.control is None else controls.controls[parent.control].label
            rows.append(
                [name, search, solution.result.status, parent_gait, control.label, kind, *errors]
            )
        r = solution.result
        print(scenario_path, search, r.status, r.nodes_expanded, r.physics_propagations,
              round(r.wall_time_s, 1), len(r.plan), flush=True)  # fmt: skip
    return rows


def main() -> None:
    out, limit, scenarios = Path(sys.argv[1]), float(sys.argv[2]), sys.argv[3:]
    with open(out, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(COLUMNS)
        for path in scenarios:
            writer.writerows(edges(path, limit))
            f.flush()


if __name__ == "__main__":
    main()
