"""Does the damaged hexapod's primitive-to-primitive swing come from the primitive's length?

    python tools/experiments/adaptation/hexapod_archive/whole_cycles.py   # markdown on stdout

Each of the library's 12 gaits walks 8 s on the hexapod without its left middle leg (the damage
of `../damage/hexapod_leg_removed.yaml` alone: no moderate draws), from the goal scenario's
start, in primitives of 1 s (the library's: 1.5 cycles of its ~1.5 Hz gaits), 4/3 s and 2 s
(2 and 3 cycles at 1.5 Hz), through `RobotRun`, the executed robot of `gaitplan solve`. Per
primitive after the first, the yaw rate dθ / duration; the table gives its mean and the largest
departure of one primitive's from that mean (deg/s).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gaitplan.plan import PlanningWorld, load_problem
from gaitplan.plan.disturbance import Disturbance, draw_disturbance, load_disturbance
from gaitplan.plan.execute import RobotRun

ROOT = Path(__file__).resolve().parents[4]
SCENARIO = ROOT / "scenarios" / "hexapod" / "goal.yaml"
DAMAGE = ROOT / "tools" / "experiments" / "adaptation" / "damage" / "hexapod_leg_removed.yaml"
PRIMITIVES_S = (1.0, 4.0 / 3.0, 2.0)
WALK_S = 8.0


def yaw_rates(problem, world, damage, gait: int, primitive_s: float) -> np.ndarray:
    """deg/s of each primitive after the first, `gait` run for `WALK_S`."""
    spec = problem.robot
    draw = draw_disturbance(damage, 0, 0, len(spec.actuators), world.model.nbody)
    run = RobotRun(world, draw, problem.scenario)
    params = problem.controls.controls[gait].params
    poses = [run.true_pose()]
    for _ in range(int(round(WALK_S / primitive_s))):
        run.run(params, primitive_s)
        poses.append(run.true_pose())
    turns = [np.angle(np.exp(1j * (b.theta - a.theta))) for a, b in zip(poses[1:], poses[2:])]
    return np.degrees(np.array(turns)) / primitive_s


def main() -> None:
    problem = load_problem(SCENARIO)
    world = PlanningWorld(problem)
    damage = Disturbance(name="leg removed", damage=load_disturbance(DAMAGE).damage)
    head = " | ".join(f"{d:.3g} s: mean, max departure" for d in PRIMITIVES_S)
    print(f"| gait (its bin) | {head} |")
    print("|---|" + "---|" * len(PRIMITIVES_S))
    for gait in range(len(problem.controls)):
        cells = []
        for primitive_s in PRIMITIVES_S:
            rates = yaw_rates(problem, world, damage, gait, primitive_s)
            cells.append(f"{rates.mean():+.1f}, {np.abs(rates - rates.mean()).max():.1f}")
        print(f"| {gait} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
