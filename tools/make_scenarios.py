"""Write the eight snake7 goal scenarios (with obstacles) and their obstacle-free twins.

    python tools/make_scenarios.py

Start at the origin facing +x; goal k (1..8) at 3 m in compass direction 45°·(k-1) (goal1 east,
then counter-clockwise), radius 0.3 m. Obstacles: a ring of eight cylinders (radius 0.25 m) at
1.5 m on the eight compass rays, so the straight line to every goal is blocked and the robot has
to thread one of the 0.65 m gaps between neighbours — reachable, but turning is limited.

`GoalRing` is the layout; `tools/experiments/planning_superball/make_scenarios.py` writes
SUPERball's ring of boulders with it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent / "scenarios"


@dataclass(frozen=True)
class GoalRing:
    """Eight goals on a circle around the start, and optionally a ring of cylinders on the same
    eight compass rays between them and the start (all lengths in metres)."""

    robot: str
    name_prefix: str  # goal k is named f"{name_prefix}goal{k}", its free twin "...free-goal{k}"
    goal_distance_m: float
    goal_radius_m: float
    ring_radius_m: float
    cylinder_radius_m: float
    cylinder_height_m: float
    half_width_m: float  # the square bounds around the origin

    def scenario(self, k: int, with_obstacles: bool, library: str) -> dict:
        """Scenario dict of goal k (1..8), with the ring of cylinders or without."""
        a = math.radians(45.0 * (k - 1))
        w = self.half_width_m
        d = {
            "name": f"{self.name_prefix}{'' if with_obstacles else 'free-'}goal{k}",
            "robot": self.robot,
            "library": library,
            "start": {"x": 0.0, "y": 0.0, "theta": 0.0},
            "goal": {
                "x": round(self.goal_distance_m * math.cos(a), 4),
                "y": round(self.goal_distance_m * math.sin(a), 4),
                "radius": self.goal_radius_m,
            },
            "bounds": {"xmin": -w, "xmax": w, "ymin": -w, "ymax": w},
            "obstacles": [],
            "planner": {"name": "astar", "time_limit_s": 300},
            "seed": 0,
        }
        if with_obstacles:
            d["obstacles"] = [
                {
                    "type": "cylinder",
                    "x": round(self.ring_radius_m * math.cos(math.radians(45.0 * j)), 4),
                    "y": round(self.ring_radius_m * math.sin(math.radians(45.0 * j)), 4),
                    "radius": self.cylinder_radius_m,
                    "height": self.cylinder_height_m,
                }
                for j in range(8)
            ]
        return d

    def write(self, root: Path, library_from_root: str) -> None:
        """goal1..8.yaml in `root` and their free twins in `root/free`; `library_from_root` is
        the library's path relative to `root` (the free twins get one more ``../``)."""
        (root / "free").mkdir(parents=True, exist_ok=True)
        for k in range(1, 9):
            for obstacles, folder, lib in (
                (True, root, library_from_root),
                (False, root / "free", "../" + library_from_root),
            ):
                path = folder / f"goal{k}.yaml"
                path.write_text(yaml.safe_dump(self.scenario(k, obstacles, lib), sort_keys=False))
                print(path)


SNAKE7_RING = GoalRing(
    robot="snake7",
    name_prefix="",
    goal_distance_m=3.0,
    goal_radius_m=0.3,
    ring_radius_m=1.5,
    cylinder_radius_m=0.25,
    cylinder_height_m=0.5,
    half_width_m=5.0,
)


if __name__ == "__main__":
    SNAKE7_RING.write(ROOT, "../libraries/snake7_boknn.json")
