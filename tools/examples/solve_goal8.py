"""Solve scenarios/goal8.yaml from Python, check the MuJoCo execution reached the goal, and
print the executed trajectory's extent (metres) as NumPy arrays.

    python tools/examples/solve_goal8.py
"""

from __future__ import annotations

from pathlib import Path

import gaitplan

ROOT = Path(__file__).resolve().parents[2]


def main() -> gaitplan.Solution:
    solution = gaitplan.solve(ROOT / "scenarios" / "goal8.yaml")
    result = solution.result
    executed = result.executed
    assert executed is not None and executed.reached_goal, result.status
    xy = executed.trajectory[:, :2]  # (n, 2) metres
    print(
        f"{result.status}: {len(result.plan)} gaits, {result.nodes_expanded} nodes expanded; "
        f"executed reached_goal={executed.reached_goal}, final xy {xy[-1].round(2)} m, "
        f"{len(executed.time_s)} samples over {executed.time_s[-1]:.1f} s"
    )
    return solution


if __name__ == "__main__":
    main()
