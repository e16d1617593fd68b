"""Closed-loop decision time: can the `replan` executor run in real time on this machine?

    python tools/bench_decisions.py [--draws 3] [--disturb moderate] [--adapt gp] [SCENARIO ...]

Executes each scenario (default: snake7's goal8, a hard scene, the Ant's goal and SUPERball's
goal2, each planned with the robustness study's clearance) with `replan` in `--draws` drawn
worlds and prints, per scenario, the decisions that chose a gait for a new primitive and their
p50 / p95 / max time as a ratio of the primitive's duration, then the same of the checks within
a primitive that let the running gait carry on; the last line is the worst p95 ratio of the
decisions (the issue's target: ≤ 0.25).
Run it on an idle machine: the decision budget is wall-clock time, so load inflates every ratio.
"""

from __future__ import annotations

import argparse
import os

import numpy as np

import gaitplan

# scenario -> the clearance (m) the robustness study plans it with
DEFAULT_SCENARIOS = {
    "scenarios/goal8.yaml": 0.1,
    "scenarios/hard/narrow_gap.yaml": 0.1,
    "scenarios/ant/goal.yaml": 0.3,
    "scenarios/superball/goal2.yaml": 0.1,
}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenarios", nargs="*")
    parser.add_argument("--draws", type=int, default=3)
    parser.add_argument("--disturb", default="moderate")
    parser.add_argument("--clearance", type=float, default=None, help="default: the study's")
    parser.add_argument("--adapt", default="none", help="the adaptation model (gaitplan.plan.adapt)")
    args = parser.parse_args()
    given = {s: 0.1 for s in args.scenarios} or DEFAULT_SCENARIOS
    chosen = {s: c if args.clearance is None else args.clearance for s, c in given.items()}
    print(f"load average {os.getloadavg()[0]:.2f} (run idle: the budget is wall-clock time)")
    worst = 0.0
    for path, clearance in chosen.items():
        solution = gaitplan.solve(
            path,
            execute="replan",
            disturb=args.disturb,
            draws=args.draws,
            clearance_m=clearance,
            adapt=args.adapt,
        )
        primitive_s = solution.controls.duration_s
        decisions = [d for e in solution.result.executions for d in e.decisions]
        latencies = np.array([d.latency_s for d in decisions if not d.continued])
        checks = np.array([d.latency_s for d in decisions if d.continued])
        if latencies.size == 0:
            print(f"{path}: no decisions (no plan)")
            continue
        worst = max(worst, np.percentile(latencies, 95) / primitive_s)
        print(
            f"{path}: primitive {primitive_s:g} s; {_shares(latencies, primitive_s)} "
            f"decisions; {_shares(checks, primitive_s)} checks within a primitive"
        )
    print(f"worst p95 decision time: {worst:.3f} of a primitive (target <= 0.25)")


def _shares(latencies: np.ndarray, primitive_s: float) -> str:
    if latencies.size == 0:
        return "0"
    p50, p95 = np.percentile(latencies, [50, 95]) / primitive_s
    return (
        f"{latencies.size} (p50 {p50:.3f}, p95 {p95:.3f}, max {latencies.max() / primitive_s:.3f}"
        " of a primitive)"
    )


if __name__ == "__main__":
    main()
