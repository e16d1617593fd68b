"""How SUPERball touches the floor while it runs a gait, in each world: why the Moon's yaw wanders.

    python -m tools.experiments.world_transfer.contact tools/experiments/world_transfer/libraries/superball_boknn_earth.json

For every gait of the library, in Earth, Mars and Moon gravity: from the settled rest state, the
CPG (initial state of seed 0) runs for the robot's settle time plus its measure time (4 + 12 s);
over the measure part it prints the share of physics steps on which no rod touches the floor
(airborne), the mean number of floor contacts, the CoM height's range (m) and the forward speed
(m/s) of the CoM. Deterministic; a few seconds of CPU per world.
"""

from __future__ import annotations

import argparse

import mujoco
import numpy as np

from gaitplan.evaluate import RobotSimulator
from gaitplan.evaluate.simulator import STATE_SPEC
from gaitplan.library import load_library
from gaitplan.robots import get_robot
from gaitplan.worlds import FLOOR_GEOM, load_world

WORLDS = ("earth", "mars", "moon")


def probe(sim: RobotSimulator, params: np.ndarray) -> dict:
    spec, model = sim.spec, sim.model
    data = mujoco.MjData(model)
    mujoco.mj_setState(model, data, sim.rest_state, STATE_SPEC)
    settle, measure = sim.steps(spec.settle_duration_s), sim.steps(spec.measure_duration_s)
    cpg0 = sim.cpg.initial_state(np.random.default_rng(0))[None, :]
    setpoints, _ = sim.cpg.run(cpg0, params[None, :], settle + measure, sim.dt_s)
    actuators = [model.actuator(a).id for a in spec.actuators]
    floor = model.geom(FLOOR_GEOM).id
    bodies = [model.body(b).id for b in spec.reference_bodies]
    mass = model.body_mass[bodies]
    contacts, com = [], []
    for k in range(settle + measure):
        data.ctrl[actuators] = setpoints[0, k]
        mujoco.mj_step(model, data)
        if k >= settle:
            c = data.contact[: data.ncon]
            contacts.append(int(np.sum((c.geom1 == floor) | (c.geom2 == floor))))
            com.append(mass @ data.xipos[bodies] / mass.sum())
    contacts, com = np.array(contacts), np.array(com)
    return {
        "airborne": float(np.mean(contacts == 0)),
        "contacts": float(contacts.mean()),
        "z_range_m": float(com[:, 2].max() - com[:, 2].min()),
        "speed_m_s": float(np.linalg.norm(com[-1, :2] - com[0, :2]) / spec.measure_duration_s),
    }


def main(library_path: str) -> None:
    spec = get_robot("superball")
    library = load_library(library_path, spec)
    print("| world | gravity (m/s²) | bin | nu (Hz) | airborne share | mean floor contacts | CoM z range (m) | CoM speed (m/s) |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|")
    for name in WORLDS:
        world = load_world(name)
        sim = RobotSimulator(spec, world=world)
        for gait in library.gaits:
            p = np.array(gait.params)
            r = probe(sim, p)
            print(f"| {name} | {world.gravity_m_s2:g} | {gait.bin} | {p[0]:.3f} | {r['airborne']:.3f} | "
                  f"{r['contacts']:.2f} | {r['z_range_m']:.3f} | {r['speed_m_s']:.3f} |", flush=True)  # fmt: skip


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("library")
    main(parser.parse_args().library)
