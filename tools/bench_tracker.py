"""The tracker's expected lookahead: how much of a `replan` decision's budget it takes.

    python tools/bench_tracker.py [--poses 100] [SCENARIO ...]

Before simulating any gait, `PathTracker.choose` ranks every gait by its expected two-primitive
motion, each move checked against the obstacles with the body sweeps (`free_controls`). For each
scenario (default: the dense field, goal8 and the Ant's goal) this times that ranking from
`--poses` random poses in the scenario's bounds, and the sweep check alone against the same
check made of every disc against every cylinder (what `free_controls` computed before it left
out the cylinders beyond the sweeps' reach: 74fdaa3 and before). It prints, per scenario, the ranking's
mean time as a share of a decision's budget (`DECISION_BUDGET` of a primitive) and the brute
force's time over `free_controls`' (a ratio above 1: the pruned check is faster), then checks that
both give the same answer from every pose. Run it on an idle machine.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from gaitplan.geometry import SE2
from gaitplan.plan import PlanningWorld, load_problem
from gaitplan.plan.adapt import Predictor
from gaitplan.plan.replan import DECISION_BUDGET
from gaitplan.plan.sweep import body_sweeps
from gaitplan.plan.tracking import PathTracker, free_controls, transform

DEFAULT_SCENARIOS = (
    "scenarios/hard/dense_field.yaml",
    "scenarios/goal8.yaml",
    "scenarios/ant/goal.yaml",
)
MARGIN_M = 0.0


def brute_free(world: PlanningWorld, pose: SE2, sweeps) -> list[bool]:
    """Every disc of every sweep against the bounds and every cylinder."""
    b = world.scenario.bounds
    cx, cy, r = np.array([(c.x, c.y, c.radius_m) for c in world.scenario.obstacles]).T
    out = []
    for sweep in sweeps:
        xy = transform(pose, sweep.centres_m)
        clear = np.minimum(
            np.minimum(xy[:, 0] - b.xmin, b.xmax - xy[:, 0]),
            np.minimum(xy[:, 1] - b.ymin, b.ymax - xy[:, 1]),
        )
        to_cylinders = np.hypot(xy[:, :1] - cx, xy[:, 1:] - cy) - r
        clear = np.minimum(clear, to_cylinders.min(axis=1))
        out.append(bool((clear >= sweep.radii_m + MARGIN_M).all()))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenarios", nargs="*", default=list(DEFAULT_SCENARIOS))
    parser.add_argument("--poses", type=int, default=100)
    args = parser.parse_args()
    for scenario in args.scenarios:
        world = PlanningWorld(load_problem(scenario).with_clearance(0.1))
        sweeps = body_sweeps(world)
        predictor = Predictor(world.problem.controls, [s.from_rest for s in sweeps])
        goal, b = world.scenario.goal, world.scenario.bounds
        waypoints = np.array([[*world.start_pose.as_array()], [goal.x, goal.y, 0.0]])
        rng = np.random.default_rng(0)
        poses = [
            SE2(rng.uniform(b.xmin, b.xmax), rng.uniform(b.ymin, b.ymax), rng.uniform(-3, 3))
            for _ in range(args.poses)
        ]
        tracker = PathTracker(world, sweeps, waypoints)
        t0 = time.perf_counter()
        for pose in poses:
            for move in tracker._expected_moves(pose, 0, predictor):
                tracker._lookahead_cost(move, 0, predictor)
        ranking_s = (time.perf_counter() - t0) / len(poses)
        t0 = time.perf_counter()
        pruned = [free_controls(world, p, sweeps, MARGIN_M).tolist() for p in poses]
        pruned_s = time.perf_counter() - t0
        t0 = time.perf_counter()
        brute = [brute_free(world, p, sweeps) for p in poses]
        brute_s = time.perf_counter() - t0
        budget_s = DECISION_BUDGET * world.problem.controls.duration_s
        same = "same answers" if pruned == brute else "DIFFERENT ANSWERS"
        print(
            f"{scenario}: {len(world.scenario.obstacles)} cylinders, "
            f"{sum(len(s.radii_m) for s in sweeps)} discs; ranking {ranking_s * 1e3:.1f} ms "
            f"= {ranking_s / budget_s:.2f} of a decision's budget; sweep check brute / pruned "
            f"{brute_s / pruned_s:.1f}; {same}"
        )


if __name__ == "__main__":
    main()
