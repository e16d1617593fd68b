"""Evaluate a 3 x 3 grid of snake7 gaits (frequency x left/right amplitude difference) in one batch
and print forward velocity (m/s) and yaw rate (°/s) for each: a larger A_L - A_R turns it right.

    python tools/examples/evaluate_grid.py
"""

from __future__ import annotations

import numpy as np

import gaitplan


def main() -> list[gaitplan.GaitOutcome]:
    robot = gaitplan.load_robot("snake7")
    names = list(robot.param_names)
    grid = []
    for nu in (0.8, 1.0, 1.2):
        for diff in (-0.1, 0.0, 0.1):
            params = np.array(robot.default_params, dtype=float)
            params[names.index("nu")] = nu
            params[names.index("A_L")] = params[names.index("A_R")] + diff
            grid.append(params)
    outcomes = gaitplan.evaluate_gaits(robot, np.array(grid), seeds=[0] * len(grid))
    for params, outcome in zip(grid, outcomes):
        print(
            f"nu {params[names.index('nu')]:.1f} Hz, A_L - A_R {params[names.index('A_L')] - params[names.index('A_R')]:+.1f} rad: "
            f"{outcome.forward_velocity_m_s:.3f} m/s, {outcome.yaw_rate_deg_s:+.1f} deg/s, bin {outcome.bin}"
        )
    return outcomes


if __name__ == "__main__":
    main()
