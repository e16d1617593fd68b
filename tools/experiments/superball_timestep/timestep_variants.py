"""Side check for the timestep study: do other contact/integrator settings converge better?

    python -m tools.experiments.superball_timestep.timestep_variants VARIANT [DT,DT,...]

VARIANT is `base` or `+`-joined changes to the superball model: `solrefT` (every geom's contact
time constant T s), `elliptic` (elliptic friction cones), `euler` / `implicitfast` / `rk4` (that
integrator), `kvD` (cable damping D N s/m).
Prints, for each documented gait at each timestep, the median over seeds 0-3 of the robust
velocity and yaw rate and the stable fraction. Output of the runs the README quotes:
tools/experiments/superball_timestep/variants.txt.
"""

from __future__ import annotations

import sys

import mujoco
import numpy as np

from gaitplan.robots import get_robot
from gaitplan.robots.superball import DOCUMENTED_GAITS
from tools.experiments.superball_timestep.timestep_study import evaluator_at

SEEDS = [0, 1, 2, 3]


def apply(variant: str, model: mujoco.MjModel) -> None:
    for change in variant.split("+"):
        if change.startswith("solref"):
            model.geom_solref[:, 0] = float(change[len("solref") :])
        elif change == "elliptic":
            model.opt.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
        elif change in ("euler", "implicitfast", "rk4"):
            model.opt.integrator = getattr(mujoco.mjtIntegrator, f"mjINT_{change.upper()}")
        elif change.startswith("kv"):
            model.actuator_biasprm[:, 2] = -float(change[len("kv") :])
        elif change != "base":
            raise SystemExit(f"unknown variant part {change!r}")


def main() -> None:
    variant = sys.argv[1]
    dts = [float(x) for x in sys.argv[2].split(",")] if len(sys.argv) > 2 else [0.01, 0.005, 0.0025]
    spec = get_robot("superball")
    for name, params in DOCUMENTED_GAITS.items():
        cells = []
        for dt in dts:
            evaluator = evaluator_at(spec, dt, lambda model: apply(variant, model))
            out = evaluator.evaluate_batch(np.tile(np.array(params), (len(SEEDS), 1)), SEEDS)
            v = np.median([o.forward_velocity_m_s for o in out])
            y = np.median([o.yaw_rate_deg_s for o in out])
            s = np.mean([o.stable for o in out])
            cells.append(f"{dt:g}: v {v:.3f} y {y:.2f} s {s:.2f}")
        print(variant, name, " | ".join(cells), flush=True)


if __name__ == "__main__":
    main()
