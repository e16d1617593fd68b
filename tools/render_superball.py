"""Render the superball at rest and mid-gait, to check the geometry by eye.

    MUJOCO_GL=egl python tools/render_superball.py [--out runs/superball-renders]

Writes rest.png (three views of the settled rest pose: side, front, top) and one strip per
documented gait (the robot at 2, 6 and 10 s of the gait from start 0). Ring cables orange,
left triangle green, right triangle blue, passive cables grey, rods red.
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

import mujoco  # noqa: E402
import numpy as np  # noqa: E402
from PIL import Image  # noqa: E402

from gaitplan.evaluate import STATE_SPEC, RobotSimulator  # noqa: E402
from gaitplan.robots import get_robot  # noqa: E402
from gaitplan.robots.superball import DOCUMENTED_GAITS  # noqa: E402


def camera(lookat, azimuth: float, elevation: float, distance: float = 3.6) -> mujoco.MjvCamera:
    cam = mujoco.MjvCamera()
    cam.lookat[:] = lookat
    cam.azimuth, cam.elevation, cam.distance = azimuth, elevation, distance
    return cam


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("runs/superball-renders"))
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    spec = get_robot("superball")
    sim = RobotSimulator(spec)
    model = sim.model
    # for the eye only: cables drawn thicker and rods redder than in the MJCF
    model.tendon_width[:] = 0.012
    for k in range(6):
        model.geom_rgba[model.geom(f"rod{k}").id] = (0.65, 0.12, 0.1, 1.0)
    data = mujoco.MjData(model)
    renderer = mujoco.Renderer(model, 560, 560)
    ids = [model.actuator(a).id for a in spec.actuators]

    mujoco.mj_setState(model, data, sim.rest_state, STATE_SPEC)
    data.ctrl[ids] = sim.cpg.rest_setpoints()
    mujoco.mj_forward(model, data)
    centre = data.subtree_com[0].copy()
    views = []
    for azimuth, elevation in ((90, -12), (0, -12), (90, -89)):
        renderer.update_scene(data, camera(centre, azimuth, elevation))
        views.append(renderer.render())
    Image.fromarray(np.concatenate(views, axis=1)).save(args.out / "rest.png")

    frames_s = (2.0, 6.0, 10.0)
    n = sim.steps(max(frames_s)) + 1
    for name, params in DOCUMENTED_GAITS.items():
        cpg = sim.cpg.initial_state(np.random.default_rng(0))
        lengths, _ = sim.cpg.run(cpg[None], np.array(params)[None], n, sim.dt_s)
        mujoco.mj_setState(model, data, sim.rest_state, STATE_SPEC)
        views = []
        for k in range(n):
            data.ctrl[ids] = lengths[0, k]
            mujoco.mj_step(model, data)
            if any(k + 1 == sim.steps(t) for t in frames_s):
                renderer.update_scene(data, camera(data.subtree_com[0], 60, -20))
                views.append(renderer.render())
        Image.fromarray(np.concatenate(views, axis=1)).save(args.out / f"{name}.png")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
