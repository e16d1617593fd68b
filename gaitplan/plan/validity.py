"""Where the robot may be: the one definition of a free pose, asked by every planner and edge.

A pose is free when the robot's footprint disc (`RobotSpec.footprint_radius_m` around the
reference point) lies inside the scenario's bounds and clear of every cylinder. Expected
(belief) edges need both tests; a simulated edge replaces the cylinder test by MuJoCo's contacts
with the real body, so it asks only `inside_bounds`. Informed A* also asks only `inside_bounds`
of a child's expected pose and leaves the cylinders to the physics check when the child is
popped: pruning those children too changes today's plans (goal8: 12 expansions / 41
propagations instead of 8 / 45), which tests/test_plan_solve.py pins.
"""

from __future__ import annotations

from dataclasses import dataclass

from gaitplan.plan.scenario import Bounds, Cylinder


@dataclass(frozen=True)
class ValidityChecker:
    bounds: Bounds
    obstacles: tuple[Cylinder, ...]
    footprint_radius_m: float

    def inside_bounds(self, x: float, y: float) -> bool:
        """The footprint disc at (x, y) m lies inside the bounds."""
        return self.bounds.contains(x, y, margin_m=self.footprint_radius_m)

    def clear_of_obstacles(self, x: float, y: float) -> bool:
        """The footprint disc at (x, y) m touches no cylinder."""
        r = self.footprint_radius_m
        return all(c.clearance_m(x, y) >= r for c in self.obstacles)

    def is_free(self, x: float, y: float) -> bool:
        return self.inside_bounds(x, y) and self.clear_of_obstacles(x, y)
