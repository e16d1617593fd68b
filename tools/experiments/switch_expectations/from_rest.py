"""Edges out of the start: the steady expectation vs the switch table's from-rest row (issue 33).

    python tools/experiments/switch_expectations/from_rest.py LIBRARY OUT.csv SCENARIO...

Computes LIBRARY's from-rest row (`gaitplan.library.switch.from_rest_row`, the library's run
seed, in the library's world) and, for every scenario and every gait, simulates the edge out of
the scenario's start (`PhysicsPropagator`, the planner's own start state and seed) and compares
the simulated end pose with the two expectations composed onto the start pose: position error
(m) and wrapped heading error (rad). One row per valid (scenario, gait) edge in OUT.csv; the medians and
90th percentiles are printed. The scenarios' start draws are not the row's draws (the row
uses ``SeedSequence([seed, REST_STREAM])``), so this is an out-of-sample check.
"""

from __future__ import annotations

import csv
import math
import sys

import numpy as np

from gaitplan.evaluate.simulator import RobotSimulator
from gaitplan.geometry import SE2, wrap_angle
from gaitplan.library import load_library
from gaitplan.library.switch import from_rest_row
from gaitplan.plan import load_problem
from gaitplan.plan.propagation import PhysicsPropagator
from gaitplan.plan.world import PlanningWorld
from gaitplan.robots import get_robot

COLUMNS = (
    "scenario", "gait", "steady_position_error_m", "steady_heading_error_rad",
    "from_rest_position_error_m", "from_rest_heading_error_rad",
)  # fmt: skip


def _errors(expected: SE2, simulated: SE2) -> tuple[float, float]:
    return (
        math.hypot(expected.x - simulated.x, expected.y - simulated.y),
        abs(wrap_angle(expected.theta - simulated.theta)),
    )


def main() -> None:
    library_path, out, *scenarios = sys.argv[1:]
    library = load_library(library_path)
    spec = get_robot(library.robot)
    params = np.array([g.params for g in library.gaits])
    row = from_rest_row(
        RobotSimulator(spec, world=library.learned_in), params, library.provenance.seed
    )
    rows = []
    for path in scenarios:
        problem = load_problem(path, library_path)
        world = PlanningWorld(problem)
        physics = PhysicsPropagator(world, drive_every_control=True)
        start = world.start_pose
        for control, rest in zip(problem.controls.controls, row.transitions):
            edge = physics.propagate(start, world.start_state, control)
            if not edge.valid:  # as run.py: validated edges only
                continue
            steady = _errors(start.compose(control.expected_delta), edge.end_pose)
            first = _errors(
                start.compose(SE2(rest.dx_m, rest.dy_m, rest.dtheta_rad)), edge.end_pose
            )
            rows.append([path, control.label, *steady, *first])
    with open(out, "w", newline="") as f:
        writer = csv.writer(f, lineterminator="\n")
        writer.writerow(COLUMNS)
        writer.writerows(rows)
    data = np.array([r[2:] for r in rows], dtype=float)
    for k, name in enumerate(COLUMNS[2:]):
        print(
            f"{name}: median {np.median(data[:, k]):.3f}, 90th percentile {np.percentile(data[:, k], 90):.3f}"
        )
    print(f"{len(rows)} edges ({len(scenarios)} scenarios x {len(library.gaits)} gaits)")


if __name__ == "__main__":
    main()
