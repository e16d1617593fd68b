"""Write the hard planning suite `scenarios/hard/` (snake7, shipped BOkNN library).

    python tools/make_hard_scenarios.py

Six scenarios where the straight line to the goal is wrong: a trap (a U of cylinders around the
start, open behind it), a zig-zag through three alternating walls, a corridor U-turn around a
dividing wall, a narrow gap in a long wall, a long field of 40 random cylinders (radius 0.15 m, 0.4 m apart), and a maze (a serpentine with a pocket). Walls
are rows of overlapping cylinders (radius 0.2 m, centres 0.3 m apart), so nothing slips through.
Every file is checked before it is written: it loads (start and goal free for the footprint) and
its start reaches the goal in the footprint-inflated cost-to-go grid (`gaitplan.plan.costmap`).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import yaml

from gaitplan.plan import load_problem, scenario_from_dict
from gaitplan.plan.costmap import cost_to_go

ROOT = Path(__file__).resolve().parent.parent / "scenarios" / "hard"
LIBRARY = "../../libraries/snake7_boknn.json"
WALL_RADIUS_M = 0.2
WALL_SPACING_M = 0.3
GOAL_RADIUS_M = 0.3


def wall(x0: float, y0: float, x1: float, y1: float) -> list[tuple[float, float, float]]:
    """Overlapping cylinders from (x0, y0) to (x1, y1), both ends included."""
    n = max(1, math.ceil(math.hypot(x1 - x0, y1 - y0) / WALL_SPACING_M))
    return [(x0 + (x1 - x0) * k / n, y0 + (y1 - y0) * k / n, WALL_RADIUS_M) for k in range(n + 1)]


def trap() -> dict:
    """A U around the start, closed ahead (x = 1.5), open behind; the goal 4 m ahead."""
    cylinders = wall(-1.5, 1.6, 1.5, 1.6) + wall(1.5, 1.6, 1.5, -1.6) + wall(1.5, -1.6, -1.5, -1.6)
    return _scenario("trap", (0.0, 0.0, 0.0), (4.0, 0.0), (-5.0, 6.0, -4.0, 4.0), cylinders)


def zigzag() -> dict:
    """Three alternating walls across the way to a goal 8 m ahead."""
    cylinders = wall(2.0, -3.0, 2.0, 1.2) + wall(4.0, 3.0, 4.0, -1.2) + wall(6.0, -3.0, 6.0, 1.2)
    return _scenario("zigzag", (0.0, 0.0, 0.0), (8.0, 0.0), (-1.0, 9.0, -3.0, 3.0), cylinders)


def corridor_uturn() -> dict:
    """A dividing wall: the goal lies just behind it, reached by a U-turn around its end."""
    cylinders = wall(-2.0, 0.0, 3.5, 0.0)
    return _scenario(
        "corridor_uturn", (0.0, 0.9, 0.0), (0.0, -0.9), (-2.0, 6.0, -1.9, 1.9), cylinders
    )


def narrow_gap() -> dict:
    """A wall across the whole width with one 0.6 m gap (between surfaces), off the straight line."""
    gap_centre_y, half_gap = 1.5, 0.3 + WALL_RADIUS_M
    cylinders = wall(2.0, -3.0, 2.0, gap_centre_y - half_gap) + wall(
        2.0, gap_centre_y + half_gap, 2.0, 3.0
    )
    return _scenario("narrow_gap", (0.0, 0.0, 0.0), (4.0, 0.0), (-1.0, 6.0, -3.0, 3.0), cylinders)


def dense_field(count: int = 40, seed: int = 7, clearance_m: float = 0.4) -> dict:
    """`count` cylinders (radius 0.15 m) placed at random over 8 m with `clearance_m` between any
    two surfaces and 0.8 m around the start and the goal."""
    radius_m = 0.15
    rng = np.random.default_rng(seed)
    start, goal = (0.0, 0.0), (8.0, 0.0)
    cylinders: list[tuple[float, float, float]] = []
    for _ in range(100_000):
        if len(cylinders) == count:
            break
        x, y = float(rng.uniform(0.6, 7.4)), float(rng.uniform(-2.6, 2.6))
        if min(math.hypot(x - p[0], y - p[1]) for p in (start, goal)) < 0.8 + radius_m:
            continue
        if all(math.hypot(x - cx, y - cy) >= 2 * radius_m + clearance_m for cx, cy, _ in cylinders):
            cylinders.append((round(x, 3), round(y, 3), radius_m))
    else:
        raise SystemExit(f"dense_field: could not place {count} cylinders")
    return _scenario("dense_field", start + (0.0,), goal, (-1.0, 9.0, -3.0, 3.0), cylinders)


def maze() -> dict:
    """Three 2.5 m columns joined top, bottom, top (a serpentine), with a dead-end pocket in the
    middle column; start at the bottom of the first column, goal at the top of the last."""
    segments = [
        (2.5, 0.0, 2.5, 4.2),  # the first column, open at the top
        (5.0, 1.8, 5.0, 6.0),  # the middle column, open at the bottom
        (5.0, 3.6, 3.6, 3.6),  # a pocket on the middle column's right, open to the left
    ]
    cylinders = [c for s in segments for c in wall(*s)]
    return _scenario("maze", (1.25, 1.0, math.pi / 2), (6.25, 5.0), (0.0, 7.5, 0.0, 6.0), cylinders)


def _scenario(name, start, goal, bounds, cylinders) -> dict:
    xmin, xmax, ymin, ymax = bounds
    return {
        "name": f"hard-{name}",
        "robot": "snake7",
        "library": LIBRARY,
        "start": {"x": start[0], "y": start[1], "theta": round(start[2], 6)},
        "goal": {"x": goal[0], "y": goal[1], "radius": GOAL_RADIUS_M},
        "bounds": {"xmin": xmin, "xmax": xmax, "ymin": ymin, "ymax": ymax},
        "obstacles": [
            {"type": "cylinder", "x": round(x, 4), "y": round(y, 4), "radius": r, "height": 0.5}
            for x, y, r in cylinders
        ],
        "planner": {"name": "astar", "time_limit_s": 300},
        "seed": 0,
    }


def check_connected(path: Path) -> float:
    """The grid's free distance (m) from the start to the goal; refuses a disconnected file."""
    problem = load_problem(path)
    sc = problem.scenario
    b = sc.bounds
    field = cost_to_go(
        (b.xmin, b.xmax, b.ymin, b.ymax),
        [(c.x, c.y, c.radius_m) for c in sc.obstacles],
        (sc.goal.x, sc.goal.y),
        sc.goal.radius_m,
        problem.robot.footprint_radius_m,
    )
    distance_m = field.lower_bound_m(sc.start.x, sc.start.y)
    if not math.isfinite(distance_m):
        raise SystemExit(f"{path}: the goal is not reachable from the start in the grid")
    return distance_m


def main() -> None:
    ROOT.mkdir(parents=True, exist_ok=True)
    for make in (trap, zigzag, corridor_uturn, narrow_gap, dense_field, maze):
        d = make()
        scenario_from_dict(d, source=d["name"], base_dir=ROOT)  # refuses a bad file before writing
        path = ROOT / f"{d['name'].removeprefix('hard-')}.yaml"
        path.write_text(yaml.safe_dump(d, sort_keys=False))
        print(
            f"{path}: {len(d['obstacles'])} cylinders, grid free distance {check_connected(path):.2f} m"
        )


if __name__ == "__main__":
    main()
