"""Write the eight snake7 goal scenarios (with obstacles) and their obstacle-free twins.

    python tools/make_scenarios.py

Start at the origin facing +x; goal k (1..8) at 3 m in compass direction 45°·(k-1) (goal1 east,
then counter-clockwise), radius 0.3 m. Obstacles: a ring of eight cylinders (radius 0.25 m) at
1.5 m on the eight compass rays, so the straight line to every goal is blocked and the robot has
to thread one of the 0.65 m gaps between neighbours — reachable, but turning is limited.
"""

from __future__ import annotations

import math
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent / "scenarios"
GOAL_DISTANCE_M = 3.0
RING_RADIUS_M = 1.5
CYLINDER_RADIUS_M = 0.25


def scenario(k: int, with_obstacles: bool, library: str) -> dict:
    a = math.radians(45.0 * (k - 1))
    d = {
        "name": f"goal{k}" if with_obstacles else f"free-goal{k}",
        "robot": "snake7",
        "library": library,
        "start": {"x": 0.0, "y": 0.0, "theta": 0.0},
        "goal": {
            "x": round(GOAL_DISTANCE_M * math.cos(a), 4),
            "y": round(GOAL_DISTANCE_M * math.sin(a), 4),
            "radius": 0.3,
        },
        "bounds": {"xmin": -5.0, "xmax": 5.0, "ymin": -5.0, "ymax": 5.0},
        "obstacles": [],
        "planner": {"name": "astar", "time_limit_s": 300},
        "seed": 0,
    }
    if with_obstacles:
        d["obstacles"] = [
            {
                "type": "cylinder",
                "x": round(RING_RADIUS_M * math.cos(math.radians(45.0 * j)), 4),
                "y": round(RING_RADIUS_M * math.sin(math.radians(45.0 * j)), 4),
                "radius": CYLINDER_RADIUS_M,
                "height": 0.5,
            }
            for j in range(8)
        ]
    return d


def main() -> None:
    (ROOT / "free").mkdir(parents=True, exist_ok=True)
    for k in range(1, 9):
        for obstacles, folder, lib in (
            (True, ROOT, "../libraries/snake7_boknn.json"),
            (False, ROOT / "free", "../../libraries/snake7_boknn.json"),
        ):
            path = folder / f"goal{k}.yaml"
            path.write_text(yaml.safe_dump(scenario(k, obstacles, lib), sort_keys=False))
            print(path)


if __name__ == "__main__":
    main()
