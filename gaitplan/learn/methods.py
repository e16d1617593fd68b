"""The thesis' library-building methods as optimisers on one ask/tell interface (ch. 4–5).

An optimiser has `n_nodes` nodes (one per yaw-rate bin: node k works on objective k);
`ask(node, rng)` returns the parameters node k wants evaluated next, given whatever has been
told so far; `tell(params, outcome)` publishes a finished evaluation to its channel. Models are
refitted lazily inside `ask`, and everything an optimiser decides is a function of the ordered
samples told so far and the `rng` it is handed, so replaying the same tells reproduces it.

- `mc`: uniform random parameters.
- `knn`: node k draws by rejection sampling from the region kNN classifier k predicts in bin k.
- `bo`: node k maximises GP-UCB (GP on channel k only) over uniform random candidates.
- `boknn`: node k maximises GP-UCB over candidates classifier k predicts in bin k.
- `boknn-transfer`: boknn whose GPs train on every bin's stable samples (ours, not the thesis').

Each declares the knobs it reads (`KNNOptions`, `BOOptions`, `BOkNNOptions`; mc has none). The
other methods live in their own modules (`gaitplan.learn.registry` lists them all).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from gaitplan.learn.acquisition import upper_confidence_bound
from gaitplan.learn.candidates import mixture_proposal, rejection_sample, uniform_candidates
from gaitplan.learn.channels import Channels
from gaitplan.learn.optimizer import MethodOptions, Optimizer
from gaitplan.learn.surrogates import BinClassifier, GPSurrogate


@dataclass(frozen=True)
class KNNOptions(MethodOptions):
    """kNN-biased sampling: the classifiers and the rejection sampler's proposal."""

    n_neighbors: int = 5  # kNN classifiers
    rejection_batch: int = 256
    rejection_max_draws: int = 1024
    local_scale: float = 0.08  # σ of the proposal's steps around a bin's samples (unit cube)
    uniform_share: float = 0.25  # of the proposal; the rest steps from the bin's samples
    # Cross-bin transfer (not in the thesis; 0 = the thesis' design, node k sees channel k only):
    anchor_transfer_bins: int = 0  # proposal steps also start from bins k-r..k+r

    def __post_init__(self) -> None:
        for name in ("n_neighbors", "rejection_batch", "rejection_max_draws"):
            self.require(name, getattr(self, name) >= 1, ">= 1")
        self.require("local_scale", self.local_scale > 0, "> 0")
        self.require("uniform_share", 0 <= self.uniform_share <= 1, "in [0, 1]")


@dataclass(frozen=True)
class GPOptions(MethodOptions):
    """A BO node's GP and its acquisition (`BONode`)."""

    kappa: float = 1.0  # UCB exploration weight (thesis: mean + σ)
    min_gp_points: int = 4  # below this a node explores (uniform / kNN-biased)
    max_gp_points: int = 150  # cap on a node's GP training set: best half + most recent half
    max_hyperopt_points: int = 40  # hyperparameters are fitted on the best of these
    hyperopt_growth: float = 3.0  # re-optimise GP hyperparameters when a channel grows this much
    gp_transfer_bins: int = 0  # not in the thesis: node k's GP also trains on bins k-r..k+r

    def __post_init__(self) -> None:
        self.require("min_gp_points", self.min_gp_points >= 1, ">= 1")
        for name in ("max_gp_points", "max_hyperopt_points"):
            self.require(name, getattr(self, name) >= 2, ">= 2")
        self.require("hyperopt_growth", self.hyperopt_growth > 1, "> 1")


@dataclass(frozen=True)
class BOOptions(GPOptions):
    n_candidates: int = 1000  # uniform candidates scored per ask


@dataclass(frozen=True)
class BOkNNOptions(KNNOptions, GPOptions):
    n_biased_candidates: int = 16  # in-bin candidates scored per ask

    def __post_init__(self) -> None:
        KNNOptions.__post_init__(self)
        GPOptions.__post_init__(self)


class ClassifierBank:
    """The N binary kNN classifiers, each refitted on all channels when new samples arrived."""

    def __init__(self, channels: Channels, n_neighbors: int):
        self.channels = channels
        self.classifiers = [BinClassifier(k, n_neighbors) for k in range(channels.n_bins)]
        self._fitted_at = [-1] * channels.n_bins

    def __getitem__(self, k: int) -> BinClassifier:
        if self._fitted_at[k] != len(self.channels):
            X, labels = self.channels.read_all()
            self.classifiers[k].fit(X, labels)
            self._fitted_at[k] = len(self.channels)
        return self.classifiers[k]


class BONode:
    """A BO node's GP on the channels it subscribes to: channel k for node k (thesis), or bins
    k-r..k+r with `gp_transfer_bins` r.

    Forward velocity is one function of the parameters whatever bin a gait lands in, so with
    r > 0 the GP also learns from neighbouring bins' samples; the node still only proposes
    points it expects in bin k (boknn's classifier does that filtering).
    """

    def __init__(self, subscribed: tuple[int, ...], channels: Channels, options: GPOptions):
        self.subscribed = subscribed
        self.channels = channels
        self.options = options
        self._kernel = None
        self._kernel_at = 0  # channel prefix the hyperparameters were optimised on
        self._model: GPSurrogate | None = None
        self._model_at = 0

    def training_set(self, cap: int, n: int | None = None) -> tuple[np.ndarray, np.ndarray]:
        """The first `n` subscribed samples (default all), at most `cap`: best half + most recent."""
        X, y = self.channels.subscribe(self.subscribed)
        X, y = X[:n], y[:n]
        if len(y) <= cap:
            return X, y
        best = np.argsort(-y, kind="stable")[: cap // 2]
        recent = np.setdiff1d(np.arange(len(y) - cap, len(y)), best)[-(cap - len(best)) :]
        keep = np.sort(np.concatenate([best, recent]))
        return X[keep], y[keep]

    def hyperopt_size(self, n: int) -> int:
        """Channel prefix the hyperparameters are optimised on when the channel holds n samples.

        The largest point of min_gp_points·growth^j not above n: a function of n alone, so a run
        that is replayed from its store (asking at other channel sizes) gets the same kernels.
        """
        o = self.options
        size = o.min_gp_points
        while math.ceil(size * o.hyperopt_growth) <= n:
            size = math.ceil(size * o.hyperopt_growth)
        return size

    def model(self) -> GPSurrogate | None:
        """The node's GP on its channel(s), or None while it has too few samples."""
        n = self.channels.count(self.subscribed)
        if n < self.options.min_gp_points:
            return None
        if n == self._model_at:
            return self._model
        size = self.hyperopt_size(n)
        if size != self._kernel_at:
            X, y = self.training_set(self.options.max_hyperopt_points, size)
            self._kernel = GPSurrogate(optimize=True).fit(X, y).kernel_
            self._kernel_at = size
        X, y = self.training_set(self.options.max_gp_points)
        self._model = GPSurrogate(self._kernel, optimize=False).fit(X, y)
        self._model_at = n
        return self._model

    def best_candidate(self, candidates: np.ndarray) -> np.ndarray:
        """The GP-UCB maximiser among `candidates` ``(n, dim)``; the first (a random draw) while
        the node has too few samples for a GP."""
        model = self.model()
        if model is None:
            return candidates[0]
        scores = upper_confidence_bound(candidates, model, self.options.kappa)
        return candidates[int(np.argmax(scores))]


def bo_nodes(channels: Channels, options: GPOptions) -> list[BONode]:
    """One BO node per bin; bins whose GPs subscribe to the same channels share one node.

    A node's model is a function of its subscribed samples alone, so sharing changes no
    proposal; it saves refitting the same GP once per bin (boknn-transfer: one GP, not N).
    """
    shared: dict[tuple[int, ...], BONode] = {}
    nodes = []
    for k in range(channels.n_bins):
        subscribed = channels.neighbourhood(k, options.gp_transfer_bins)
        if subscribed not in shared:
            shared[subscribed] = BONode(subscribed, channels, options)
        nodes.append(shared[subscribed])
    return nodes


class MonteCarlo(Optimizer):
    """Uniform random parameters; the node index only labels the evaluation."""

    name = "mc"
    summary = "uniform random gaits"

    def _ask_unit(self, node, rng):
        return uniform_candidates(rng, 1, self.box.dim)[0]


class KNNBiased(Optimizer):
    """Node k samples where kNN classifier k predicts bin k (rejection sampling, §4.4)."""

    name = "knn"
    summary = "rejection sampling where kNN classifier k predicts bin k"
    Options = KNNOptions

    def __init__(self, spec, options=None, seed=0):
        super().__init__(spec, options, seed)
        self.classifiers = ClassifierBank(self.channels, self.options.n_neighbors)

    def biased_candidates(self, node: int, rng: np.random.Generator, n: int) -> np.ndarray:
        """``(n, dim)`` unit points classifier `node` predicts in bin `node` (with fallback)."""
        o = self.options
        anchors, _ = self.channels.subscribe(
            self.channels.neighbourhood(node, o.anchor_transfer_bins)
        )
        proposal = mixture_proposal(anchors, o.local_scale, o.uniform_share)
        candidates, _ = rejection_sample(
            rng, self.classifiers[node], proposal, n, o.rejection_batch, o.rejection_max_draws
        )
        return candidates

    def _ask_unit(self, node, rng):
        return self.biased_candidates(node, rng, 1)[0]


class BayesOpt(Optimizer):
    """N GP-UCB nodes over uniform random candidates; node k trains on channel k only."""

    name = "bo"
    summary = "GP-UCB per bin over uniform candidates"
    Options = BOOptions

    def __init__(self, spec, options=None, seed=0):
        super().__init__(spec, options, seed)
        self.nodes = bo_nodes(self.channels, self.options)

    def candidates(self, node: int, rng: np.random.Generator) -> np.ndarray:
        """``(n, dim)`` unit points node `node` scores."""
        return uniform_candidates(rng, self.options.n_candidates, self.box.dim)

    def _ask_unit(self, node, rng):
        return self.nodes[node].best_candidate(self.candidates(node, rng))


class BOkNN(BayesOpt, KNNBiased):
    """The thesis method: BO node k maximises GP-UCB over candidates classifier k puts in bin k."""

    name = "boknn"
    summary = "the thesis': GP-UCB per bin over kNN-biased candidates"
    Options = BOkNNOptions

    def candidates(self, node, rng):
        return self.biased_candidates(node, rng, self.options.n_biased_candidates)


class BOkNNTransfer(BOkNN):
    """boknn whose node GPs learn from every stable sample, whatever its bin (not in the thesis).

    Forward velocity is one function of the parameters; the bins only split it by turn rate,
    and the fastest gaits of all bins share one region of the box (they differ mainly in the
    steering parameters). So node k's GP trains on every bin's channel, and the kNN
    classifier still keeps its candidates in bin k. Same as boknn with `gp_transfer_bins` at
    least the number of bins (tools/experiments/compare_snake7_variants: r = 1 helps, all helps
    more).
    """

    name = "boknn-transfer"
    summary = "boknn whose GPs train on every bin's stable gaits"

    def __init__(self, spec, options=None, seed=0):
        options = options or self.Options()
        if options.gp_transfer_bins == 0:
            options = replace(options, gp_transfer_bins=spec.n_bins)
        super().__init__(spec, options, seed)


DECLARED_METHODS = (MonteCarlo, KNNBiased, BayesOpt, BOkNN, BOkNNTransfer)
"""The methods of this module, in the order the CLI lists them (`gaitplan.learn.registry`)."""
