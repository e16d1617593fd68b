"""The switch table against a direct simulation, and against the steady expectation."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from gaitplan import api
from gaitplan.cli import main
from gaitplan.evaluate.measure import transition_from_windows
from gaitplan.evaluate.simulator import RobotSimulator
from gaitplan.geometry import relative_pose
from gaitplan.library import load_library
from gaitplan.library.switch import (
    FROM_REST_STARTS,
    _end_pose,
    add_from_rest,
    compute_switches,
    from_rest_row,
    n_snapshots,
)

ROOT = Path(__file__).resolve().parents[1]
TURN_BIN, STRAIGHT_BIN = 0, 7  # snake7: the hardest right turn and straight ahead


@pytest.fixture(scope="module")
def tiny(snake7):
    """The shipped BOkNN library cut to a turning and a straight gait, without switches."""
    lib = load_library(ROOT / "libraries" / "snake7_boknn.json", snake7)
    gaits = tuple(g for g in lib.gaits if g.bin in (TURN_BIN, STRAIGHT_BIN))
    return dataclasses.replace(lib, gaits=gaits, switch=None)


def _direct_switch(spec, simulator, turn, straight, seed):
    """Gait `turn` for settle + k primitives in one rollout, then `straight` for one primitive,
    for k = 1..K: the relative poses, pooled as the table pools them."""
    rng = np.random.default_rng(np.random.SeedSequence([seed, TURN_BIN]))
    cpg0 = simulator.cpg.initial_state(rng)
    step = simulator.steps(spec.primitive_duration_s)
    rel = []
    for k in range(1, n_snapshots(spec) + 1):
        n = simulator.steps(spec.settle_duration_s) + k * step
        before = simulator.rollout(simulator.rest_state, cpg0, turn, n)
        after = simulator.rollout(before.physics_state, before.cpg_state, straight, step)
        t0, t1 = before.trace, after.trace
        start = np.array([[*t0.reference_xy_m[0, -1], t0.heading_rad[0, -1]]])
        end = np.array([[*t1.reference_xy_m[0, -1], t1.heading_rad[0, -1]]])
        rel.append(relative_pose(start, end)[0])
    return transition_from_windows(np.array(rel), spec.primitive_duration_s)


@pytest.mark.slow
def test_switch_table_matches_a_direct_simulation_and_differs_from_steady(snake7, tiny):
    table = compute_switches(tiny, snake7, workers=1)
    # the pairs' chains and switches, and the from-rest row
    assert table.n_simulated == n_snapshots(snake7) * 2 * 2 + 2 * FROM_REST_STARTS
    assert table.n_dropped == 0 and len(table.from_rest) == 2
    # a version-2 table gains the same from-rest row alone (what --from-rest-only writes)
    v2 = dataclasses.replace(
        table, from_rest=None, n_rest_starts=None, n_simulated=n_snapshots(snake7) * 2 * 2
    )
    upgraded = add_from_rest(dataclasses.replace(tiny, switch=v2), snake7)
    assert upgraded.switch == table and upgraded.schema_version == 3
    assert table.transitions[0][0] is None and table.transitions[1][1] is None
    pair = table.transitions[0][1]  # turn -> straight
    simulator = RobotSimulator(snake7)
    turn, straight = (np.array(g.params) for g in tiny.gaits)
    direct = _direct_switch(snake7, simulator, turn, straight, tiny.provenance.seed)
    # chained rollouts restart MuJoCo's solver warm start: equal to well under a millimetre
    assert np.allclose(
        [pair.dx_m, pair.dy_m, pair.dtheta_rad],
        [direct.dx_m, direct.dy_m, direct.dtheta_rad],
        atol=1e-3,
    )
    assert np.allclose(pair.cov, direct.cov, atol=1e-4)
    # physics: right after the hard right turn the straight gait still turns right
    steady = tiny.gaits[1].transition
    sd_theta = np.sqrt(pair.cov[2][2] + steady.cov[2][2])
    assert steady.dtheta_rad - pair.dtheta_rad > 3 * sd_theta
    assert pair.dtheta_rad < -0.1


@pytest.mark.slow
def test_add_switches_keeps_the_gaits_and_writes_v2(tmp_path, snake7, tiny):
    tiny.save(tmp_path / "v1.json")
    upgraded = api.add_switches(tmp_path / "v1.json", tmp_path / "v2.json", workers=1)
    again = load_library(tmp_path / "v2.json", snake7)
    assert again == upgraded and again.schema_version == 3
    cli = CliRunner().invoke(
        main,
        [
            "library",
            "add-switches",
            str(tmp_path / "v1.json"),
            "--out",
            str(tmp_path / "cli.json"),
            "--workers",
            "1",
        ],
    )
    assert cli.exit_code == 0, cli.output
    assert "switch table 2×2" in cli.output and "64 primitives simulated" in cli.output
    assert (
        load_library(tmp_path / "cli.json", snake7) == upgraded
    )  # one worker or another: the same
    assert again.gaits == tiny.gaits and again.provenance == tiny.provenance


@pytest.mark.slow
def test_the_from_rest_row_predicts_a_planners_first_edge_and_steady_does_not(snake7, tiny):
    simulator = RobotSimulator(snake7)
    params = np.array([g.params for g in tiny.gaits])
    row = from_rest_row(simulator, params, tiny.provenance.seed)
    assert row.n_simulated == 2 * FROM_REST_STARTS and row.n_dropped == 0
    rest = simulator.pose_of(simulator.rest_state)
    start = np.array([[rest.x, rest.y, rest.theta]])
    for j, gait in enumerate(tiny.gaits):
        t, steady = row.transitions[j], gait.transition
        sd_theta = np.sqrt(t.cov[2][2])
        for seed in (1, 2, 3):  # planners' starts: CPG draws the row did not use
            cpg = simulator.cpg.initial_state(np.random.default_rng(seed))
            run = simulator.rollout(simulator.rest_state, cpg, params[j], simulator.steps(1.0))
            dx, dy, dtheta = relative_pose(start, _end_pose(run.trace))[0]
            assert np.hypot(dx - t.dx_m, dy - t.dy_m) < 0.1
            assert abs(dtheta - t.dtheta_rad) < 3 * sd_theta + 0.05
            # physics: from rest with fresh oscillators the gait covers far less than steady
            assert np.hypot(dx - steady.dx_m, dy - steady.dy_m) > 0.25
        assert np.hypot(t.dx_m, t.dy_m) < 0.7 * np.hypot(steady.dx_m, steady.dy_m)
