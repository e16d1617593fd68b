"""The tensegrity is built right and behaves as physics says: settles, pulls only, rolls."""

from __future__ import annotations

from importlib import resources

import mujoco
import numpy as np
import pytest
from scipy.spatial import ConvexHull

from gaitplan.evaluate import RobotSimulator
from gaitplan.evaluate.measure import forward_velocity_m_s
from gaitplan.robots.superball import DOCUMENTED_GAITS
from gaitplan.robots.superball_mjcf import mjcf

STATE = mujoco.mjtState.mjSTATE_FULLPHYSICS


@pytest.fixture(scope="module")
def sim(superball):
    return RobotSimulator(superball)


def rest_data(sim):
    data = mujoco.MjData(sim.model)
    mujoco.mj_setState(sim.model, data, sim.rest_state, STATE)
    data.ctrl[[sim.model.actuator(a).id for a in sim.spec.actuators]] = sim.cpg.rest_setpoints()
    mujoco.mj_forward(sim.model, data)
    return data


def cable_nodes(model, name):
    """The two node indices a cable tendon joins."""
    t = model.tendon(name)
    adr = int(model.tendon_adr[t.id])
    sites = [int(model.wrap_objid[adr]), int(model.wrap_objid[adr + 1])]
    return tuple(sorted(int(model.site(s).name.removeprefix("node")) for s in sites))


def rod_overlap_m(model, data) -> float:
    """Deepest penetration between two rods (0 when none touch)."""
    rods = {model.geom(f"rod{k}").id for k in range(6)}
    depth = 0.0
    for c in data.contact[: data.ncon]:
        if c.geom1 in rods and c.geom2 in rods:
            depth = max(depth, -float(c.dist))
    return depth


def test_mjcf_is_what_the_generator_writes():
    assert mjcf() == resources.files("gaitplan.robots").joinpath("superball.xml").read_text()


def test_six_bar_icosahedral_pattern(superball, sim):
    m = sim.model
    data = rest_data(sim)
    cables = {m.tendon(i).name: cable_nodes(m, m.tendon(i).name) for i in range(m.ntendon)}
    assert len(cables) == 24 and len(set(cables.values())) == 24
    degree = np.bincount([n for pair in cables.values() for n in pair], minlength=12)
    assert (degree == 4).all()  # every end node holds 4 cables
    for pair in cables.values():  # no cable joins the two ends of one rod
        assert pair[0] // 2 != pair[1] // 2
    # the 20 faces of the body's hull each hold at least one actuated cable (thesis §3.2)
    nodes = np.array([data.site(f"node{i}").xpos for i in range(12)])
    hull = ConvexHull(nodes)
    assert len(hull.simplices) == 20
    actuated = {cables[a] for a in superball.actuators}
    assert len(actuated) == 12
    for face in hull.simplices:
        edges = {
            tuple(sorted((int(a), int(b))))
            for a, b in ((0, 1), (1, 2), (0, 2))
            for a, b in [(face[a], face[b])]
        }
        assert edges & actuated, f"face {sorted(face)} has no actuated cable"
    # the ring is one closed 6-cycle; the triangles are closed and on opposite sides (left +y)
    ring = [cables[f"ring{k}"] for k in range(6)]
    assert all(len(set(ring[k]) & set(ring[(k + 1) % 6])) == 1 for k in range(6))
    for side in ("left", "right"):
        tri = [cables[f"{side}{k}"] for k in range(3)]
        assert len({n for pair in tri for n in pair}) == 3
    y = {
        side: np.mean([nodes[n][1] for k in range(3) for n in cables[f"{side}{k}"]])
        for side in ("left", "right")
    }
    assert y["left"] > 0.4 > -0.4 > y["right"]
    lengths = [
        np.linalg.norm(data.site(f"node{2 * k}").xpos - data.site(f"node{2 * k + 1}").xpos)
        for k in range(6)
    ]
    assert np.allclose(lengths, 1.6)


def test_rest_state_is_settled(sim):
    m = sim.model
    data = rest_data(sim)
    com0 = data.subtree_com[0].copy()
    length0 = data.ten_length.copy()
    assert np.abs(data.qvel).max() < 1e-2
    for _ in range(sim.steps(3.0)):
        mujoco.mj_step(m, data)
    assert abs(data.subtree_com[0][2] - com0[2]) < 1e-3
    assert np.linalg.norm(data.subtree_com[0][:2] - com0[:2]) < 2e-3
    assert np.abs(data.ten_length - length0).max() < 1e-3
    assert rod_overlap_m(m, data) < 2e-3


def test_every_cable_pulls_at_rest_and_none_can_push(sim):
    m = sim.model
    data = rest_data(sim)
    force = data.actuator_force  # negative = tension on the tendon
    assert force.max() < -50.0, f"a cable is (nearly) slack at rest: {force.max():.1f} N"
    assert (m.actuator_forcelimited == 1).all() and (m.actuator_forcerange[:, 1] == 0).all()
    # move one rod 0.2 m along cable passive0, still moving that way: the cable is shorter than
    # its rest length and shortening, so a spring-damper would push; this one gives exactly 0
    i, j = cable_nodes(m, "passive0")
    rod = f"rod{i // 2}"
    step = data.site(f"node{j}").xpos - data.site(f"node{i}").xpos
    step *= 0.2 / np.linalg.norm(step)
    q, v = m.jnt_qposadr[m.joint(rod).id], m.jnt_dofadr[m.joint(rod).id]
    data.qpos[q : q + 3] += step
    data.qvel[:] = 0.0
    data.qvel[v : v + 3] = 2.0 * step
    mujoco.mj_forward(m, data)
    cable = m.tendon("passive0").id
    assert data.ten_length[cable] < sim.cpg.rest_length_m - 0.05
    assert data.ten_velocity[cable] < -0.1
    assert data.actuator_force[m.actuator("passive0").id] == 0.0


@pytest.mark.slow
def test_rods_never_pass_through_each_other_while_rolling(superball, sim):
    n = sim.steps(10.0)
    cpg = sim.cpg.initial_state(np.random.default_rng(0))
    setpoints, _ = sim.cpg.run(cpg[None], superball.default_params[None], n, sim.dt_s)
    m = sim.model
    data = rest_data(sim)
    ids = [m.actuator(a).id for a in superball.actuators]
    worst = 0.0
    for k in range(n):
        data.ctrl[ids] = setpoints[0, k]
        mujoco.mj_step(m, data)
        worst = max(worst, rod_overlap_m(m, data))
    assert worst < 5e-3


@pytest.mark.slow
def test_zero_amplitudes_give_no_net_motion(superball, superball_evaluator):
    still = superball.params_from_mapping({"A_L": 0.0, "A_C": 0.0, "A_R": 0.0})
    (starts,) = superball_evaluator.evaluate_starts(still[None], [0])
    for s in starts:
        assert abs(s.velocity_m_s) < 0.05
    assert abs(superball_evaluator.evaluate(still, 0).forward_velocity_m_s) < 0.05


@pytest.mark.slow
def test_default_gait_rolls_at_a_steady_rate(superball, sim):
    """Every start of the documented default gait travels >= 0.15 m/s, steady to ±30 %."""
    ev_steps = sim.steps(superball.settle_duration_s + superball.measure_duration_s)
    rng = np.random.default_rng(0)
    cpg = np.stack([sim.cpg.initial_state(rng) for _ in range(3)])
    result = sim.rollout(sim.rest_state, cpg, np.tile(superball.default_params, (3, 1)), ev_steps)
    tr = result.trace
    first = int(round(superball.settle_duration_s / tr.sample_dt_s))
    for i in range(3):
        xy, heading = tr.reference_xy_m[i, first:], tr.heading_rad[i, first:]
        windows = [
            forward_velocity_m_s(x, h, tr.sample_dt_s)
            for x, h in zip(np.array_split(xy, 3), np.array_split(heading, 3))
        ]
        assert min(windows) >= 0.15, windows
        assert max(windows) <= 1.3 * np.mean(windows) and min(windows) >= 0.7 * np.mean(windows)


@pytest.mark.slow
def test_crawl_straight_is_robustly_stable_and_nearly_straight(superball_evaluator):
    """The documented in-bin gait: every start fast enough and steady, turning under 1.5 deg/s."""
    out = superball_evaluator.evaluate(np.array(DOCUMENTED_GAITS["crawl-straight"]), 0)
    assert out.stable
    assert out.forward_velocity_m_s > 0.2
    assert abs(out.yaw_rate_deg_s) < 1.5


@pytest.mark.slow
def test_same_seed_is_bit_identical_and_seed_matters(superball, superball_evaluator):
    p = superball.params_from_mapping({"A_L": 0.1})
    a, b, c = superball_evaluator.evaluate_batch(np.stack([p, p, p]), [3, 3, 4])
    assert a.to_dict() == b.to_dict()
    assert a.to_dict() != c.to_dict()


@pytest.mark.slow
def test_outcome_does_not_depend_on_the_batch(superball, superball_evaluator):
    p = superball.params_from_mapping({"nu": 0.9, "dphi": -2.1, "A_C": 0.21, "A_R": 0.11})
    other = superball.params_from_mapping({"nu": 0.3})
    alone = superball_evaluator.evaluate(p, 5)
    batched = superball_evaluator.evaluate_batch(np.stack([other, p]), [1, 5])[1]
    assert alone.to_dict() == batched.to_dict()
