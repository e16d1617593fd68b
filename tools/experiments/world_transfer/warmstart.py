"""Why a solved plan can miss when executed: the executor carries MuJoCo's solver warm start
across edges, the planner's rollouts start every edge from a zero warm start.

    python -m tools.experiments.world_transfer.warmstart SCENARIO.yaml LIBRARY.json [--world W]

Solves the scenario (in world W when given: its `world:` replaced) as `cross.py` does, prints
the executed outcome as `gaitplan solve` reports it, then executes the same plan again with
`qacc_warmstart` cleared at every edge boundary (what the planner's rollouts see) and prints
that outcome and where each run ended against the plan's last waypoint. Nothing is changed in
gaitplan: `mujoco.mj_step` is wrapped for the second execution only and restored after.

Since `gaitplan.plan.execute` clears the warm start at every edge itself (the fix this script
led to), both lines print the same outcome; the README's table was made before the fix.
"""

from __future__ import annotations

import argparse
import dataclasses

import mujoco
import numpy as np

import gaitplan.plan.execute as execute
from gaitplan import api
from gaitplan.plan import load_scenario
from gaitplan.worlds import resolve_world


def main(scenario_path: str, library: str, world: str | None) -> None:
    scenario = load_scenario(scenario_path)
    if world is not None:
        scenario = dataclasses.replace(scenario, world=resolve_world(world))
    solution = api.solve(scenario, library=library, heuristic_weight=2.5, allow_world_mismatch=True)
    r = solution.result
    if r.executed is None:
        print(f"{scenario.name}: {r.status}, no plan")
        return
    plan_end = np.array(r.waypoints[-1][:2])
    ends = np.cumsum([solution.world.simulator.steps(d) for _, d in r.plan]).tolist()
    step, taken = mujoco.mj_step, [0]

    def step_with_edge_reset(model, data) -> None:
        if taken[0] in ends:
            data.qacc_warmstart[:] = 0.0
        step(model, data)
        taken[0] += 1

    execute.mujoco.mj_step = step_with_edge_reset
    try:
        again = execute.execute_plan(solution.world, list(r.plan))
    finally:
        execute.mujoco.mj_step = step
    for label, ex in (("as executed", r.executed), ("warm start reset per edge", again)):
        off = np.linalg.norm(ex.trajectory[-1, :2] - plan_end)
        print(f"{scenario.name} in {scenario.world.name}, {label}: reached_goal={ex.reached_goal} "
              f"collided={ex.collided} final distance {ex.final_distance_m:.3f} m, "
              f"{off:.3f} m from the plan's end")  # fmt: skip


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario")
    parser.add_argument("library")
    parser.add_argument("--world", default=None)
    args = parser.parse_args()
    main(args.scenario, args.library, args.world)
