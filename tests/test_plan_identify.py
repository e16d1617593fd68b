"""Identifying the world's physics while executing (``--adapt sysid``)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import gaitplan
from gaitplan.geometry import SE2
from gaitplan.plan import PlanningWorld, load_problem
from gaitplan.plan.identify import (
    PhysicsGuess,
    PhysicsIdentifier,
    physics_guesses,
    settled_start,
)
from gaitplan.worlds import GRAVITY_PRESETS_M_S2

ROOT = Path(__file__).resolve().parents[1]
GOAL1 = ROOT / "scenarios" / "goal1.yaml"
MARS = PhysicsGuess(1.0, GRAVITY_PRESETS_M_S2["mars"])


def test_a_guess_simulates_its_own_physics_and_leaves_the_nominal_model_alone():
    world = PlanningWorld(load_problem(GOAL1))
    friction = world.model.geom_friction[:, 0].copy()
    slippery_mars = PhysicsGuess(0.5, GRAVITY_PRESETS_M_S2["mars"]).world(world)
    assert slippery_mars.model.opt.gravity[2] == pytest.approx(-3.71)
    assert np.allclose(slippery_mars.model.geom_friction[:, 0], 0.5 * friction)
    assert world.model.opt.gravity[2] == pytest.approx(-9.81)
    assert np.array_equal(world.model.geom_friction[:, 0], friction)
    # the robot starts at rest as it settles under the guess's gravity, at the scenario's start
    physics, pose = settled_start(slippery_mars)
    assert pose.x == pytest.approx(world.start_pose.x, abs=0.01)
    assert not np.array_equal(physics, world.start_state.physics)


def test_the_guesses_start_with_the_nominal_physics_and_cover_every_gravity_preset():
    guesses = physics_guesses(GRAVITY_PRESETS_M_S2["earth"])
    assert guesses[0] == PhysicsGuess(1.0, 9.81)
    assert {g.gravity_m_s2 for g in guesses} == set(GRAVITY_PRESETS_M_S2.values())
    assert len(set(guesses)) == len(guesses)


def test_the_identifier_prefers_the_guess_that_simulated_what_was_observed():
    guesses = physics_guesses(9.81)
    ident = PhysicsIdentifier(guesses, [np.zeros(3)] * len(guesses), [SE2(0, 0, 0)] * len(guesses))
    assert ident.likeliest == guesses[0]  # the nominal physics' head start
    observed = SE2(0.3, 0.0, 0.1)
    motions = [SE2(0.3, 0.0, 0.1) if g == MARS else SE2(-0.5, 0.5, -1.0) for g in guesses]
    ends = [(np.full(3, k), m) for k, m in enumerate(motions)]
    ident.observe(list(range(len(guesses))), motions, ends, observed, with_heading=True)
    assert ident.likeliest == MARS
    k = guesses.index(MARS)
    assert np.array_equal(ident.states[k], np.full(3, k)) and ident.poses[k] == observed
    assert not ident.plausible.all()  # the far-off guesses are not simulated again


@pytest.mark.slow
def test_replan_identifies_mars_when_the_robot_runs_there(tmp_path):
    mars = tmp_path / "mars.yaml"
    mars.write_text("name: on-mars-only\nworld: mars\n")
    solution = gaitplan.solve(GOAL1, execute="replan", disturb=mars, adapt="sysid")
    decisions = solution.result.executed.decisions
    assert decisions[-1].physics == MARS.name
    nominal = gaitplan.solve(GOAL1, execute="replan", adapt="sysid")
    assert {d.physics for d in nominal.result.executed.decisions} == {PhysicsGuess(1.0, 9.81).name}
    assert nominal.result.executed.reached_goal


def test_the_policy_does_not_take_sysid_one_line_error(tmp_path):
    out = subprocess.run(
        [sys.executable, "-m", "gaitplan.cli", "solve", str(GOAL1), "--execute", "policy",
         "--adapt", "sysid"],
        capture_output=True, text=True, cwd=tmp_path,
    )  # fmt: skip
    assert out.returncode == 1
    assert out.stderr.count("\n") == 1 and "adapt: policy takes none of sysid" in out.stderr
    assert not any(tmp_path.iterdir())
    with pytest.raises(gaitplan.InputError, match="adapt: open-loop takes none of gp"):
        gaitplan.solve(GOAL1, adapt="gp")
    with pytest.raises(gaitplan.InputError, match="adapt: policy takes none of sysid"):
        gaitplan.robustness(
            [GOAL1], ["replan", "policy"], ["none"], tmp_path / "out", adapt="sysid"
        )


def test_a_benchmark_runs_each_executor_with_the_adaptations_it_takes():
    """The registry alone says which cells a benchmark runs: open loop once, unadapted, whatever
    is asked; the policy every model asked for but `sysid`."""
    from gaitplan.plan.executors import get_executor

    asked = ("gp", "sysid", "per-gait")
    assert get_executor("open-loop").runs_with(asked) == ("none",)
    assert get_executor("policy").runs_with(asked) == ("gp", "per-gait")
    assert get_executor("replan").runs_with(asked) == asked
    assert get_executor("policy").runs_with(("sysid",)) == ()
