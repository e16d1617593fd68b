"""The ask/tell interface every library-search method implements, and the knobs they share."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gaitplan.evaluate.outcome import GaitOutcome
from gaitplan.learn.channels import Channels
from gaitplan.learn.space import UnitBox
from gaitplan.robots.spec import RobotSpec

__all__ = ["MethodOptions", "Optimizer"]


@dataclass(frozen=True)
class MethodOptions:
    """Knobs shared by the methods (defaults are what the shipped libraries used)."""

    n_neighbors: int = 5  # kNN classifiers
    n_candidates: int = 1000  # bo: uniform candidates scored per ask
    n_biased_candidates: int = 16  # boknn: in-bin candidates scored per ask
    rejection_batch: int = 256
    rejection_max_draws: int = 1024
    local_scale: float = 0.08  # σ of the proposal's steps around a bin's samples (unit cube)
    uniform_share: float = 0.25  # of the proposal; the rest steps from the bin's samples
    kappa: float = 1.0  # UCB exploration weight (thesis: mean + σ)
    min_gp_points: int = 4  # below this a node explores (uniform / kNN-biased)
    max_gp_points: int = 150  # cap on a node's GP training set: best half + most recent half
    max_hyperopt_points: int = 40  # hyperparameters are fitted on the best of these
    hyperopt_growth: float = 3.0  # re-optimise GP hyperparameters when a channel grows this much
    # Cross-bin transfer (not in the thesis; 0 = the thesis' design, node k sees channel k only):
    gp_transfer_bins: int = 0  # bo/boknn: node k's GP also trains on bins k-r..k+r
    anchor_transfer_bins: int = 0  # knn/boknn: proposal steps also start from bins k-r..k+r
    gp_elites_n_initial: int = 10  # gp-elites: uniform asks before its model (initial design)
    gp_elites_explore_every: int = 3  # gp-elites: every k-th ask seeks a faster family (0: never)


class Optimizer:
    """Base of the ask/tell optimisers: the unit box and the N + 1 channels every method
    publishes to."""

    name = ""

    def __init__(self, spec: RobotSpec, options: MethodOptions | None = None, seed: int = 0):
        """`seed` is the run's seed: methods with internal random state (pyribs' emitters)
        seed it from this, so their state is a function of (seed, the tells)."""
        self.spec = spec
        self.options = options or MethodOptions()
        self.seed = seed
        self.box = UnitBox.for_robot(spec)
        self.channels = Channels(spec.n_bins, self.box.dim)

    @property
    def n_nodes(self) -> int:
        return self.spec.n_bins

    def ask(self, node: int, rng: np.random.Generator) -> np.ndarray:
        """Parameters ``(n_params,)`` node `node` wants evaluated next."""
        return self.box.from_unit(self._ask_unit(node, rng))

    def tell(self, params: np.ndarray, outcome: GaitOutcome) -> int:
        """Publish one finished evaluation; returns its channel."""
        return self.channels.publish(self.box.to_unit(params), outcome)

    def _ask_unit(self, node: int, rng: np.random.Generator) -> np.ndarray:
        raise NotImplementedError
