"""Render any robot at rest (side, front, top) and walking its default gait, to check it by eye.

    MUJOCO_GL=egl python tools/render_robot.py scenarios/hexapod/robot.yaml --out hexapod.png

Top row: the settled rest pose from the side, the front and above. Bottom row: the default gait
after 1, 2 and 3 s from the rest state. The camera distance is 3 × the robot's extent.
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

SIZE_PX = 400


def _view(renderer, data, lookat, azimuth, elevation, distance) -> np.ndarray:
    cam = mujoco.MjvCamera()
    cam.lookat[:] = lookat
    cam.azimuth, cam.elevation, cam.distance = azimuth, elevation, distance
    renderer.update_scene(data, cam)
    return renderer.render()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("robot", help="a robot's name or a robot file's path")
    parser.add_argument("--out", type=Path, required=True, help="the PNG to write")
    args = parser.parse_args()
    spec = get_robot(args.robot)
    sim = RobotSimulator(spec)
    model = sim.model
    data = mujoco.MjData(model)
    renderer = mujoco.Renderer(model, SIZE_PX, SIZE_PX)
    ids = [model.actuator(a).id for a in spec.actuators]
    mujoco.mj_setState(model, data, sim.rest_state, STATE_SPEC)
    data.ctrl[ids] = sim.cpg.rest_setpoints()
    mujoco.mj_forward(model, data)
    centre = data.subtree_com[0].copy()
    distance = 3.0 * spec.footprint_radius_m
    top = [
        _view(renderer, data, centre, az, el, distance) for az, el in ((90, -5), (0, -5), (90, -89))
    ]
    frames_s = (1.0, 2.0, 3.0)
    n = sim.steps(max(frames_s))
    setpoints, _ = sim.cpg.run(
        sim.cpg.initial_state(np.random.default_rng(0))[None],
        spec.default_params[None],
        n,
        sim.dt_s,
    )
    bottom = []
    for k in range(n):
        data.ctrl[ids] = setpoints[0, k]
        mujoco.mj_step(model, data)
        if any(k + 1 == sim.steps(t) for t in frames_s):
            bottom.append(_view(renderer, data, data.subtree_com[0], 120, -25, distance))
    image = np.concatenate([np.concatenate(top, axis=1), np.concatenate(bottom, axis=1)], axis=0)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(image).save(args.out)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
