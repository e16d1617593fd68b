"""Mirror test (issue 24): the mirror-image robot turns the other way, so the code is
mirror-equivariant; the robot itself is not mirror-symmetric on the face it rests on, so the
mirror image of a gait's signals on the *same* robot does not turn the other way.

The study with 50 sampled gaits: tools/experiments/superball_mirror.
"""

from __future__ import annotations

from dataclasses import replace

import mujoco
import numpy as np
import pytest

from gaitplan.evaluate import Evaluator, RobotSimulator
from gaitplan.robots.superball import DOCUMENTED_GAITS, ROD_LENGTH_M
from gaitplan.robots.superball_mjcf import (
    MIRROR,
    cable_topology,
    mjcf,
    node_positions,
    world_nodes,
)

# the inversion of the actuated structure (node p -> -p), checked below
INVERSION = {
    **{f"ring{k}": f"ring{(k + 3) % 6}" for k in range(6)},
    **{f"left{k}": f"right{k}" for k in range(3)},
    **{f"right{k}": f"left{k}" for k in range(3)},
}


CRAWL = np.array(DOCUMENTED_GAITS["crawl"])  # turns left at ~13 deg/s, the same from every start


@pytest.fixture(scope="module")
def crawl_original(superball):
    return Evaluator(superball).evaluate(CRAWL, seed=0)


def test_mirror_model_is_the_reflection_with_the_same_cables():
    original, topo = world_nodes()
    mirrored, topo_m = world_nodes(mirror=True)
    assert np.allclose(mirrored, original @ MIRROR.T) and topo_m == topo
    model = mujoco.MjModel.from_xml_string(mjcf(mirror=True))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    sites = np.array([data.site(f"node{i}").xpos for i in range(12)])
    assert np.allclose(sites, mirrored, atol=1e-5)  # the MJCF writes 6 decimals


def test_inversion_maps_the_actuated_cables_as_stated():
    nodes = node_positions(ROD_LENGTH_M)
    topo = cable_topology(nodes)
    names = {
        c: f"{role}{k}" for role in ("ring", "left", "right") for k, c in enumerate(topo[role])
    }
    opposite = [int(np.argmin(np.linalg.norm(nodes + p, axis=1))) for p in nodes]
    for (i, j), name in names.items():
        assert names[tuple(sorted((opposite[i], opposite[j])))] == INVERSION[name]


@pytest.mark.slow
def test_mirror_robot_turns_the_other_way(superball, crawl_original):
    model = mujoco.MjModel.from_xml_string(mjcf(mirror=True))
    mirrored = Evaluator(superball, simulator=RobotSimulator(superball, model=model))
    b = mirrored.evaluate(CRAWL, seed=0)
    assert crawl_original.yaw_rate_deg_s > 5.0
    assert b.yaw_rate_deg_s == pytest.approx(-crawl_original.yaw_rate_deg_s, abs=0.01)
    assert b.forward_velocity_m_s == pytest.approx(crawl_original.forward_velocity_m_s, abs=1e-3)
    assert b.stable == crawl_original.stable


@pytest.mark.slow
def test_mirror_image_signals_on_the_same_robot_still_turn_left(superball, crawl_original):
    """crawl's signals moved by the inversion (the relabelling that makes the mirror robot the
    original turned over) turn left faster, not right: the robot resting on its face has no
    mirror symmetry."""
    inverted = replace(superball, actuators=tuple(INVERSION[a] for a in superball.actuators))
    yaw_inverted = Evaluator(inverted).evaluate(CRAWL, seed=0).yaw_rate_deg_s
    assert crawl_original.yaw_rate_deg_s > 5.0 and yaw_inverted > 5.0
