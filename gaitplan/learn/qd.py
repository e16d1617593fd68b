"""MAP-Elites (Mouret & Clune 2015) as a library-building method, backed by pyribs.

A modern quality-diversity peer for the thesis' methods, on the same ask/tell interface, budget
and executors: the pyribs `GridArchive` of `gaitplan.learn.archive`, one cell per yaw-rate
bin, holds the fastest stable gait per bin, and a pyribs `GaussianEmitter` proposes mutations
of its elites, clipped to the box. While the archive
is empty it samples uniformly, like the other methods and Mouret & Clune's random initial
solutions. (An earlier version used the emitter's N(centre, 0.5) there, clipped: a third of
each coordinate's draws sat on a bound, and on superball that is where the fast gaits are;
tools/experiments/compare_superball/README.md.) Unstable gaits are not inserted (feasibility by
rejection).

Replay-safe like the other methods: the archive is a function of the tells, and every ask builds
a one-solution emitter seeded from the loop's per-evaluation rng, so a resumed run asks the same.
Install with ``pip install 'gaitplan[qd]'`` (PyPI name `ribs`; `pyribs` on PyPI is a placeholder).
"""

from __future__ import annotations

import numpy as np

from gaitplan.evaluate.outcome import GaitOutcome
from gaitplan.learn.archive import MUTATION_SIGMA, bin_measure, grid_archive
from gaitplan.learn.candidates import uniform_candidates
from gaitplan.learn.optimizer import MethodOptions, Optimizer
from gaitplan.robots.spec import RobotSpec


class MapElites(Optimizer):
    name = "map-elites"
    summary = "MAP-Elites on a pyribs archive (gaitplan[qd])"

    def __init__(self, spec: RobotSpec, options: MethodOptions | None = None, seed: int = 0):
        super().__init__(spec, options, seed)
        self.archive = grid_archive(spec, self.name)

    def measure(self, yaw_rate_deg_s: float, forward_velocity_m_s: float | None = None) -> float:
        """Position of a gait on the bin axis: bin k spans [k, k + 1) (`bin_measure`)."""
        return bin_measure(self.spec, yaw_rate_deg_s, forward_velocity_m_s)

    def _ask_unit(self, node, rng):
        from ribs.emitters import GaussianEmitter

        if self.archive.empty:
            return uniform_candidates(rng, 1, self.box.dim)[0]
        emitter = GaussianEmitter(
            self.archive,
            sigma=MUTATION_SIGMA,
            x0=np.full(self.box.dim, 0.5),
            bounds=[(0.0, 1.0)] * self.box.dim,
            batch_size=1,
            seed=int(rng.integers(2**31 - 1)),
        )
        return emitter.ask()[0]

    def tell(self, params: np.ndarray, outcome: GaitOutcome) -> int:
        channel = super().tell(params, outcome)
        if outcome.stable and outcome.bin is not None:
            self.archive.add(
                self.box.to_unit(params)[None, :],
                np.array([outcome.forward_velocity_m_s]),
                np.array([[self.measure(outcome.yaw_rate_deg_s, outcome.forward_velocity_m_s)]]),
            )
        return channel


DECLARED_METHODS = (MapElites,)
