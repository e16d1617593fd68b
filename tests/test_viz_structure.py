"""The recording's tensegrity drawing: rods and cables where MuJoCo has them, at every sample."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from gaitplan.api import make_scenario, solve, write_recording
from gaitplan.evaluate import RobotSimulator
from gaitplan.viz.readback import read_recording
from gaitplan.viz.structure import structure_of

STATE = mujoco.mjtState.mjSTATE_FULLPHYSICS


@pytest.mark.slow  # 1.9 s: the simulator settles the structure first
def test_rods_and_cables_are_where_mujoco_puts_them_while_the_robot_moves(superball):
    sim = RobotSimulator(superball)
    model = sim.model
    data = mujoco.MjData(model)
    mujoco.mj_setState(model, data, sim.rest_state, STATE)
    bodies = tuple(superball.reference_bodies)
    ids = [model.body(b).id for b in bodies]
    rng = np.random.default_rng(0)
    actuators = [model.actuator(a).id for a in superball.actuators]
    pos, quat, sites, rod_ends = [], [], [], []
    for _ in range(4):  # the structure moved and deformed between samples
        data.ctrl[actuators] = sim.cpg.rest_setpoints() - rng.uniform(0, 0.2, len(actuators))
        for _ in range(50):
            mujoco.mj_step(model, data)
        pos.append(data.xpos[ids].copy())
        quat.append(data.xquat[ids].copy())
        sites.append(data.site_xpos.copy())
        rods = [model.geom(f"rod{k}").id for k in range(6)]
        axis = data.geom_xmat[rods].reshape(-1, 3, 3)[:, :, 2] * model.geom_size[rods, 1:2]
        rod_ends.append(np.stack([data.geom_xpos[rods] - axis, data.geom_xpos[rods] + axis], 1))
    st = structure_of(model, bodies, np.array(pos), np.array(quat))
    assert len(st.rod_names) == 6 and len(st.cable_names) == model.ntendon == 24
    assert set(st.rod_bodies) == set(bodies)
    np.testing.assert_allclose(st.rod_ends, np.array(rod_ends), atol=1e-9)
    lengths = np.linalg.norm(st.rod_ends[:, :, 1] - st.rod_ends[:, :, 0], axis=-1)
    np.testing.assert_allclose(lengths, 1.6, atol=1e-9)  # 1.6 m rods, end point to end point
    for t, points in enumerate(st.cable_points):
        adr = model.tendon_adr[t]
        ends = [model.wrap_objid[adr], model.wrap_objid[adr + 1]]
        assert points.shape == (4, 2, 3)
        np.testing.assert_allclose(points, np.array(sites)[:, ends], atol=1e-9)
    assert not np.allclose(st.cable_points[0][0], st.cable_points[0][-1])  # it moved


def test_a_robot_without_cables_has_no_structure(snake7):
    sim = RobotSimulator(snake7)
    bodies = tuple(snake7.reference_bodies)
    n = len(bodies)
    assert (
        structure_of(sim.model, bodies, np.zeros((2, n, 3)), np.tile([1.0, 0, 0, 0], (2, n, 1)))
        is None
    )


@pytest.mark.slow
def test_a_superball_recording_shows_its_6_rods_and_24_cables_at_every_sample(tmp_path):
    scenario = make_scenario(
        name="sb-near", robot="superball", start=(0, 0, 0), goal=(1.0, 0, 0.5),
        bounds=(-5, 5, -5, 5), library="libraries/superball_boknn.json",
    )  # fmt: skip
    solution = solve(scenario)
    assert solution.result.executed is not None, solution.result.status
    data = read_recording(write_recording(solution, tmp_path / "sb.rrd"))
    n = len(solution.result.executed.time_s)
    rods, cables = data["/world/robot/rods"], data["/world/robot/cables"]
    assert "sim_time" in rods.timelines and rods.rows == cables.rows == n
    assert all(len(frame) == 6 for frame in rods.components["LineStrips3D:strips"])
    assert all(len(frame) == 24 for frame in cables.components["LineStrips3D:strips"])
    first, last = (np.array(rods.components["LineStrips3D:strips"][k]) for k in (0, -1))
    assert np.linalg.norm(last.mean(axis=(0, 1))[:2] - first.mean(axis=(0, 1))[:2]) > 0.3  # rolled
    assert not [k for k in data if k.startswith("/world/robot/rod") and k.endswith("/shape")]
