"""Method semantics on synthetic outcomes (no simulation): channels, classifiers, BO nodes."""

from __future__ import annotations

import numpy as np
import pytest

from gaitplan.evaluate import GaitOutcome, Transition
from gaitplan.learn import (
    BayesOpt,
    BOkNNOptions,
    BONode,
    BOOptions,
    Channels,
    KNNBiased,
    KNNOptions,
    make_method,
    uniform_candidates,
)


@pytest.fixture(autouse=True)
def single_threaded():
    """As in the build loop: BLAS/OpenMP pools only contend on a machine full of simulations."""
    from threadpoolctl import threadpool_limits

    with threadpool_limits(1):
        yield


def synthetic_outcome(params, velocity: float, bin_index: int | None) -> GaitOutcome:
    return GaitOutcome(
        params=tuple(float(v) for v in params),
        seed=0,
        forward_velocity_m_s=float(velocity),
        yaw_rate_deg_s=0.0,
        yaw_rate_spread_deg_s=0.0,
        stable=bin_index is not None,
        bin=bin_index,
        diverged=False,
        tipped=False,
        transition=Transition.zero(1.0),
    )


def landscape(spec, x_unit):
    """A toy gait space: the bin follows x0 (only where x1 < 0.5), velocity rises with x2."""
    if x_unit[1] >= 0.5:
        return 0.0, None
    return 0.2 + 0.5 * x_unit[2], int(min(x_unit[0] * spec.n_bins, spec.n_bins - 1))


def tell_uniform(optimizer, spec, n, seed=0):
    rng = np.random.default_rng(seed)
    for x in uniform_candidates(rng, n, spec.n_params):
        velocity, b = landscape(spec, x)
        params = optimizer.box.from_unit(x)
        optimizer.tell(params, synthetic_outcome(params, velocity, b))


def test_channels_publish_to_bin_or_negative(snake7):
    channels = Channels(snake7.n_bins, 2)
    assert channels.publish([0.1, 0.2], synthetic_outcome([0, 0], 0.5, 3)) == 3
    assert channels.publish([0.3, 0.4], synthetic_outcome([0, 0], 0.0, None)) == snake7.n_bins
    X, y = channels.subscribe(3)
    assert X.tolist() == [[0.1, 0.2]] and y.tolist() == [0.5]
    X_all, labels = channels.read_all()
    assert len(X_all) == 2 and labels.tolist() == [3, snake7.n_bins]


def test_rejection_sampler_candidates_are_predicted_in_bin(snake7):
    optimizer = KNNBiased(snake7)
    tell_uniform(optimizer, snake7, 600)
    rng = np.random.default_rng(1)
    for k in (2, 7, 12):
        candidates = optimizer.biased_candidates(k, rng, 32)
        assert 1 <= len(candidates) <= 32 and candidates.shape[1] == snake7.n_params
        assert optimizer.classifiers[k].predict(candidates).all()
        # ... which biases sampling: uniform draws land in bin k with probability 1/30 here
        truth = [landscape(snake7, x)[1] == k for x in candidates]
        assert np.mean(truth) > 4 / 30
    # the classifiers read every channel, positives and negatives alike
    assert all(optimizer.classifiers[k].n_samples_ == 600 for k in range(snake7.n_bins))
    # a knn ask is a point of its own node's predicted region
    params = optimizer.ask(7, rng)
    assert optimizer.classifiers[7].predict(optimizer.box.to_unit(params)[None])[0]


def test_rejection_sampler_falls_back_when_nothing_is_predicted(snake7):
    optimizer = KNNBiased(snake7)
    rng = np.random.default_rng(0)
    for x in uniform_candidates(rng, 50, snake7.n_params):  # only negatives so far
        params = optimizer.box.from_unit(x)
        optimizer.tell(params, synthetic_outcome(params, 0.0, None))
    candidates = optimizer.biased_candidates(4, rng, 8)
    assert candidates.shape == (8, snake7.n_params)
    assert not optimizer.classifiers[4].predict(candidates).any()
    assert ((candidates >= 0) & (candidates <= 1)).all()


@pytest.mark.parametrize("method", ["bo", "boknn"])
def test_bo_node_trains_only_on_its_channel(snake7, method):
    optimizer = make_method(method, snake7)
    tell_uniform(optimizer, snake7, 300)
    k = 5
    gp = optimizer.nodes[k].model().gp_
    X_k, _ = optimizer.channels.subscribe(k)
    assert len(X_k) >= 3
    assert np.array_equal(np.sort(gp.X_train_, axis=0), np.sort(X_k, axis=0))
    # a sample published to any other channel leaves node k's model untouched
    model_before = optimizer.nodes[k].model()
    x = np.full(snake7.n_params, 0.25)
    other = synthetic_outcome(optimizer.box.from_unit(x), 0.9, 6)
    optimizer.tell(optimizer.box.from_unit(x), other)
    optimizer.tell(optimizer.box.from_unit(x), synthetic_outcome(x, 0.0, None))
    assert optimizer.nodes[k].model() is model_before
    # ... while one on channel k is trained on
    optimizer.tell(optimizer.box.from_unit(x), synthetic_outcome(x, 0.9, k))
    assert len(optimizer.nodes[k].model().gp_.X_train_) == len(X_k) + 1


def test_channels_subscribe_several_in_publication_order(snake7):
    channels = Channels(snake7.n_bins, 1)
    for i, b in enumerate([4, 2, None, 3, 4, 9]):
        channels.publish([i], synthetic_outcome([0], 0.1 * i, b))
    assert channels.neighbourhood(3, 1) == (2, 3, 4)
    assert channels.neighbourhood(0, 2) == (0, 1, 2)
    assert channels.neighbourhood(snake7.n_bins - 1, 1) == (snake7.n_bins - 2, snake7.n_bins - 1)
    X, y = channels.subscribe(channels.neighbourhood(3, 1))
    assert X[:, 0].tolist() == [0, 1, 3, 4] and np.allclose(y, [0.0, 0.1, 0.3, 0.4])
    assert channels.count((2, 3, 4)) == 4 and channels.count(9) == 1


def test_gp_transfer_trains_node_on_neighbouring_bins(snake7):
    optimizer = make_method("boknn", snake7, BOkNNOptions(gp_transfer_bins=1))
    tell_uniform(optimizer, snake7, 300)
    k = 5
    X_near, _ = optimizer.channels.subscribe((4, 5, 6))
    gp = optimizer.nodes[k].model().gp_
    assert len(gp.X_train_) == len(X_near) > optimizer.channels.count(k)
    # a sample two bins away is not trained on; one in a neighbouring bin is
    model_before = optimizer.nodes[k].model()
    x = np.full(snake7.n_params, 0.25)
    optimizer.tell(optimizer.box.from_unit(x), synthetic_outcome(x, 0.9, 7))
    assert optimizer.nodes[k].model() is model_before
    optimizer.tell(optimizer.box.from_unit(x), synthetic_outcome(x, 0.9, 6))
    assert len(optimizer.nodes[k].model().gp_.X_train_) == len(X_near) + 1


def test_anchor_transfer_proposes_near_neighbouring_bins_before_the_bin_is_reached(snake7):
    """With no sample in bin k yet, transfer steps from bin k±1's samples instead of uniform."""
    options = KNNOptions(anchor_transfer_bins=1, uniform_share=0.0, local_scale=0.01)
    optimizer = KNNBiased(snake7, options)
    anchor = np.full(snake7.n_params, 0.3)
    optimizer.tell(optimizer.box.from_unit(anchor), synthetic_outcome(anchor, 0.5, 8))
    candidates = optimizer.biased_candidates(7, np.random.default_rng(0), 8)
    assert np.abs(candidates - anchor).max() < 0.1
    thesis = KNNBiased(snake7, KNNOptions(uniform_share=0.0, local_scale=0.01))
    thesis.tell(thesis.box.from_unit(anchor), synthetic_outcome(anchor, 0.5, 8))
    assert np.abs(thesis.biased_candidates(7, np.random.default_rng(0), 8) - anchor).max() > 0.3


def test_boknn_asks_inside_the_predicted_bin(snake7):
    optimizer = make_method("boknn", snake7)
    tell_uniform(optimizer, snake7, 400)
    rng = np.random.default_rng(3)
    for k in (3, 9):
        x = optimizer.box.to_unit(optimizer.ask(k, rng))
        assert optimizer.classifiers[k].predict(x[None])[0]


def smooth(x: np.ndarray) -> float:
    """A smooth bump with its maximum 1.0 at (0.7, 0.2, 0.5, 0.35)."""
    centre = np.array([0.7, 0.2, 0.5, 0.35])
    return float(np.exp(-8.0 * np.sum((x - centre) ** 2)))


@pytest.mark.slow
def test_gp_ucb_node_beats_random_search_at_equal_budget():
    dim, budget, n_seeds = 4, 40, 5
    wins, bo_best, rs_best = 0, [], []
    for seed in range(n_seeds):
        rng = np.random.default_rng(seed)
        channels = Channels(1, dim)
        node = BONode(0, channels, BOOptions())
        for _ in range(budget):
            candidates = uniform_candidates(rng, 1000, dim)
            x = node.best_candidate(candidates)
            channels.publish(x, synthetic_outcome(x, smooth(x), 0))
        bo = channels.subscribe(0)[1].max()
        rs = max(
            smooth(x) for x in uniform_candidates(np.random.default_rng(100 + seed), budget, dim)
        )
        bo_best.append(bo)
        rs_best.append(rs)
        wins += bo > rs
    assert wins >= 4, (bo_best, rs_best)
    assert np.mean(bo_best) > np.mean(rs_best) + 0.1


@pytest.mark.slow
def test_steppers_are_replayable(snake7):
    """Same tells + same per-ask generators => same asks (what --resume relies on)."""
    asks = []
    for _ in range(2):
        optimizer = BayesOpt(snake7)
        tell_uniform(optimizer, snake7, 120)
        asks.append([optimizer.ask(k, np.random.default_rng(k)) for k in range(snake7.n_bins)])
    assert np.array_equal(np.array(asks[0]), np.array(asks[1]))


def test_replay_reproduces_asks_whatever_sizes_the_nodes_were_asked_at(snake7):
    """A node asked along the way and one asked only after a replay agree (kill + --resume)."""
    rng = np.random.default_rng(0)
    xs = uniform_candidates(rng, 240, snake7.n_params)
    live, replayed = make_method("bo", snake7), make_method("bo", snake7)
    for i, x in enumerate(xs):
        velocity, b = landscape(snake7, x)
        params = live.box.from_unit(x)
        live.tell(params, synthetic_outcome(params, velocity, b))
        replayed.tell(params, synthetic_outcome(params, velocity, b))
        if i % 15 == 0:
            live.ask(4, np.random.default_rng(i))  # fits node 4 at many intermediate sizes
    assert np.array_equal(
        live.ask(4, np.random.default_rng(9)), replayed.ask(4, np.random.default_rng(9))
    )


def test_boknn_transfer_gps_see_every_stable_sample(snake7):
    optimizer = make_method("boknn-transfer", snake7)
    every_bin = tuple(range(snake7.n_bins))  # not the negative channel
    assert all(node.subscribed == every_bin for node in optimizer.nodes)
    assert make_method("boknn", snake7).nodes[5].subscribed == (5,)
    assert make_method("boknn-transfer", snake7, BOkNNOptions(gp_transfer_bins=1)).nodes[
        5
    ].subscribed == (4, 5, 6)
    # ... through one shared node, which proposes what one node per bin would
    shared = make_method("boknn-transfer", snake7)
    assert len({id(node) for node in shared.nodes}) == 1
    assert len({id(node) for node in make_method("boknn", snake7).nodes}) == snake7.n_bins
    per_bin = make_method("boknn-transfer", snake7)
    per_bin.nodes = [
        BONode(every_bin, per_bin.channels, per_bin.options) for _ in range(snake7.n_bins)
    ]
    for optimizer in (shared, per_bin):
        tell_uniform(optimizer, snake7, 200)
    for k in (0, 3, 3, 9, 14):
        assert np.array_equal(
            shared.ask(k, np.random.default_rng(k)), per_bin.ask(k, np.random.default_rng(k))
        )
