"""MAP-Elites on pyribs: the archive holds the fastest stable gait per bin; asks mutate elites."""

from __future__ import annotations

import numpy as np
import pytest

from gaitplan.evaluate import GaitOutcome, Transition
from gaitplan.learn import make_method


def outcome(params, velocity, yaw, stable=True, spec=None):
    return GaitOutcome(
        params=tuple(float(v) for v in params), seed=0, forward_velocity_m_s=velocity,
        yaw_rate_deg_s=yaw, yaw_rate_spread_deg_s=0.0, stable=stable,
        bin=spec.bin_of(yaw) if stable else None, diverged=False, tipped=False,
        transition=Transition.zero(1.0),
    )  # fmt: skip


@pytest.mark.slow
def test_archive_keeps_the_fastest_stable_gait_per_bin(snake7):
    me = make_method("map-elites", snake7)
    a, b, c = (me.box.from_unit(np.full(snake7.n_params, v)) for v in (0.2, 0.5, 0.8))
    me.tell(a, outcome(a, 0.4, 0.0, spec=snake7))
    me.tell(b, outcome(b, 0.9, 1.0, spec=snake7))  # same bin (7), faster: replaces a
    me.tell(c, outcome(c, 2.0, 0.0, stable=False, spec=snake7))  # unstable: never an elite
    assert me.archive.stats.num_elites == 1
    elite = me.archive.data()
    assert np.isclose(elite["objective"][0], 0.9)
    assert np.allclose(elite["solution"][0], me.box.to_unit(b))
    assert me.measure(snake7.yaw_rate_bin_edges_deg_s[3]) == 3.0


@pytest.mark.slow
def test_asks_are_mutations_of_elites_and_replayable(snake7):
    me = make_method("map-elites", snake7)
    elite = me.box.from_unit(np.full(snake7.n_params, 0.3))
    me.tell(elite, outcome(elite, 0.8, 40.0, spec=snake7))
    asks = [me.ask(0, np.random.default_rng(i)) for i in range(20)]
    distance = [np.abs(me.box.to_unit(x) - 0.3).max() for x in asks]
    assert max(distance) < 0.6 and np.median(distance) < 0.25  # near the elite, σ = 0.1
    again = [me.ask(0, np.random.default_rng(i)) for i in range(20)]
    assert np.array_equal(np.array(asks), np.array(again))


@pytest.mark.slow  # over a second: kept out of the fast loop
def test_asks_are_uniform_while_the_archive_is_empty(snake7):
    """No elite yet: uniform in the box, like the other methods (never piled on its faces)."""
    me = make_method("map-elites", snake7)
    x = np.array([me.box.to_unit(me.ask(0, np.random.default_rng(i))) for i in range(400)])
    assert not np.isclose(x, 0.0).any() and not np.isclose(x, 1.0).any()
    assert np.allclose(x.mean(axis=0), 0.5, atol=0.05)
    assert np.allclose(x.std(axis=0), np.sqrt(1 / 12), atol=0.03)
