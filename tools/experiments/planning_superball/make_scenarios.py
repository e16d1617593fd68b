"""Write the eight SUPERball goal scenarios (a ring of boulders) and their obstacle-free twins.

    python -m tools.experiments.planning_superball.make_scenarios

SUPERball has no front: its heading is its direction of travel (`heading_kind`
travel-direction), so a start's `theta` only rotates the settled rest pose about the vertical
axis and every scenario starts with theta 0. Compass directions are in the world frame: goal k
(1..8) lies `GOAL_DISTANCE_M` from the origin in direction 45°·(k-1) from +x (goal1 east, then
counter-clockwise), radius 0.5 m. Obstacles: eight boulders (cylinders, radius 0.4 m, 0.8 m
tall: half a rod length, too tall to roll over) on a 4 m ring on the same eight rays, so the
straight line to every goal is blocked; neighbours are 2.26 m apart, wider than the robot's
footprint diameter (1.8 m), so every gap is passable.
"""

from __future__ import annotations

import math
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[3] / "scenarios" / "superball"
GOAL_DISTANCE_M = 6.5
GOAL_RADIUS_M = 0.5
RING_RADIUS_M = 4.0
BOULDER_RADIUS_M = 0.4
BOULDER_HEIGHT_M = 0.8
HALF_WIDTH_M = 10.0


def scenario(k: int, with_obstacles: bool, library: str) -> dict:
    """Scenario dict of goal k (1..8), with the ring of boulders or without."""
    a = math.radians(45.0 * (k - 1))
    d = {
        "name": f"superball-goal{k}" if with_obstacles else f"superball-free-goal{k}",
        "robot": "superball",
        "library": library,
        "start": {"x": 0.0, "y": 0.0, "theta": 0.0},
        "goal": {
            "x": round(GOAL_DISTANCE_M * math.cos(a), 4),
            "y": round(GOAL_DISTANCE_M * math.sin(a), 4),
            "radius": GOAL_RADIUS_M,
        },
        "bounds": {
            "xmin": -HALF_WIDTH_M,
            "xmax": HALF_WIDTH_M,
            "ymin": -HALF_WIDTH_M,
            "ymax": HALF_WIDTH_M,
        },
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
                "radius": BOULDER_RADIUS_M,
                "height": BOULDER_HEIGHT_M,
            }
            for j in range(8)
        ]
    return d


def main() -> None:
    (ROOT / "free").mkdir(parents=True, exist_ok=True)
    for k in range(1, 9):
        for obstacles, folder, lib in (
            (True, ROOT, "../../libraries/superball_boknn.json"),
            (False, ROOT / "free", "../../../libraries/superball_boknn.json"),
        ):
            path = folder / f"goal{k}.yaml"
            path.write_text(yaml.safe_dump(scenario(k, obstacles, lib), sort_keys=False))
            print(path)


if __name__ == "__main__":
    main()
