"""Evaluate every gait of the shipped boknn libraries (seed 0) under the installed MuJoCo.

python -m tools.experiments.mujoco_versions.run OUT.json

Writes {"mujoco": version, robot: [[v m/s, yaw deg/s, dx m, dy m, dtheta rad], ...] per gait};
`compare.py` reads several such files and says which versions agree, and by how much.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import mujoco
import numpy as np

from gaitplan.evaluate import Evaluator
from gaitplan.robots import get_robot

ROOT = Path(__file__).resolve().parents[3]
ROBOTS = ("snake7", "superball", "ant")


def main(out: str) -> None:
    result: dict = {"mujoco": mujoco.__version__}
    for robot in ROBOTS:
        spec = get_robot(robot)
        evaluator = Evaluator(spec, n_threads=1)
        gaits = json.loads((ROOT / f"libraries/{robot}_boknn.json").read_text())["gaits"]
        rows = []
        for gait in gaits:
            o = evaluator.evaluate(np.array(gait["params"]), seed=0)
            t = o.transition
            rows.append([o.forward_velocity_m_s, o.yaw_rate_deg_s, t.dx_m, t.dy_m, t.dtheta_rad])
        result[robot] = rows
        result[f"{robot}_model_hash"] = spec.model_hash()
    Path(out).write_text(json.dumps(result, indent=1) + "\n")


if __name__ == "__main__":
    main(sys.argv[1])
