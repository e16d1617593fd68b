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

from pathlib import Path

from tools.make_scenarios import GoalRing

ROOT = Path(__file__).resolve().parents[3] / "scenarios" / "superball"
SUPERBALL_RING = GoalRing(
    robot="superball",
    name_prefix="superball-",
    goal_distance_m=6.5,
    goal_radius_m=0.5,
    ring_radius_m=4.0,
    cylinder_radius_m=0.4,  # boulders: half a rod length tall, too tall to roll over
    cylinder_height_m=0.8,
    half_width_m=10.0,
)

if __name__ == "__main__":
    SUPERBALL_RING.write(ROOT, "../../libraries/superball_boknn.json")
