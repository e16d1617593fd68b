"""BOP-Elites (Kent & Branke 2023; Kent et al. 2024) as a library-building method, via pyribs.

pyribs' `BayesianOptimizationEmitter`: one multi-output GP (Matérn kernel, hyperparameters
refitted on every tell) of the objective and the measure over all samples, and the Expected
Joint Improvement of Elites (EJIE) acquisition — the expected gain of the archive's summed
objective — maximised by pattern search (pymoo) from the best of 10,000 Sobol points.
Archive: a `GridArchive` with one cell per yaw-rate bin (`gaitplan.learn.archive.bin_measure`),
objective = forward velocity (m/s) of stable in-bin gaits, `min_obj` = 0 m/s; unstable and
out-of-bin gaits are told to the emitter (its GP) with objective 0 and their yaw rate's bin
position, which teaches the GP where nothing is gained, and are never added to the archive.

Settings, for a 5–9-D space: `batch_size` = 1 (the emitter's docs: "recommended … for sample
efficiency"), `search_nrestarts` = 5 (pyribs' default), no entropy term and no archive
upscaling (our bins are fixed by the library format), and 10·d initial Sobol points (the
usual space-filling start for GP-based BO in d dimensions; BOP-Elites needs an initial
design and pyribs leaves its size to the user). `BayesianOptimizationScheduler` only adds the
upscaling, so the emitter is driven directly, as pyribs' scheduler would.

Asynchronous on the loop's workers: each ask is one EJIE maximisation on what has been told
so far (in-flight points are not penalised: pyribs has no pending-point model). Replay: the
GP and archive are functions of the tells, and each ask's Sobol draw is seeded from the
evaluation's own generator, but the emitter's mis-/over-specification counters change
inside `ask` and restart at 0 when a run resumes, so a resumed BOP-Elites run continues
without losing or repeating an evaluation, not bit-identical to an uninterrupted one.
Needs pymoo (``pip install 'gaitplan[qd]'``).
"""

from __future__ import annotations

import warnings

import numpy as np

from gaitplan.errors import InputError
from gaitplan.evaluate.outcome import GaitOutcome
from gaitplan.learn.archive import bin_measure, grid_archive, run_seed
from gaitplan.learn.candidates import uniform_candidates
from gaitplan.learn.optimizer import MethodOptions, Optimizer
from gaitplan.robots.spec import RobotSpec

INITIAL_PER_DIM = 10  # initial Sobol design: 10·d points
SEARCH_RESTARTS = 5
MATCH_TOL = 1e-9


class BOPElites(Optimizer):
    name = "bop-elites"
    summary = "pyribs' BOP-Elites: one GP, EJIE acquisition (gaitplan[qd])"

    def __init__(self, spec: RobotSpec, options: MethodOptions | None = None, seed: int = 0):
        super().__init__(spec, options, seed)
        self.archive = grid_archive(spec, self.name, seed=run_seed(seed, 30))
        from ribs.emitters import BayesianOptimizationEmitter

        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", UserWarning)  # Sobol sizes: not powers of 2
                self.emitter = BayesianOptimizationEmitter(
                    self.archive,
                    bounds=[(0.0, 1.0)] * self.box.dim,
                    search_nrestarts=SEARCH_RESTARTS,
                    min_obj=0.0,
                    num_initial_samples=INITIAL_PER_DIM * self.box.dim,
                    batch_size=1,
                    seed=run_seed(seed, 31),
                )
        except ImportError:
            raise InputError(
                f"method {self.name} needs pymoo: pip install 'gaitplan[qd]' (package `pymoo`)"
            ) from None
        self.initial = self.emitter.initial_solutions.copy()
        self.initial_told = np.zeros(len(self.initial), dtype=bool)
        self.initial_handed = np.zeros(len(self.initial), dtype=bool)  # this session only

    def _ask_unit(self, node, rng):
        from scipy.stats.qmc import Sobol

        left = np.flatnonzero(~(self.initial_told | self.initial_handed))
        if len(left):
            self.initial_handed[left[0]] = True
            return self.initial[left[0]].copy()
        if self.emitter.num_evals == 0:  # the whole initial design is still running
            return uniform_candidates(rng, 1, self.box.dim)[0]
        self.emitter._sobol = Sobol(d=self.box.dim, scramble=True, seed=rng)  # replayable draw
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)  # 10,000 Sobol points: not a power of 2
            return np.clip(self.emitter.ask()[0], 0.0, 1.0)

    def tell(self, params: np.ndarray, outcome: GaitOutcome) -> int:
        channel = super().tell(params, outcome)
        x = self.box.to_unit(params)
        distance = np.abs(self.initial - x).max(axis=1)
        hit = np.flatnonzero(distance <= MATCH_TOL)
        if len(hit):
            self.initial_told[hit[0]] = True
        feasible = outcome.stable and outcome.bin is not None
        objective = np.array([outcome.forward_velocity_m_s if feasible else 0.0])
        measures = np.array(
            [[bin_measure(self.spec, outcome.yaw_rate_deg_s, outcome.forward_velocity_m_s)]]
        )
        if feasible:
            add_info = self.archive.add(x[None, :], objective, measures)
        else:  # never an elite; the GP still learns it
            add_info = {"status": np.zeros(1, dtype=np.int32), "value": np.zeros(1)}
        self.emitter.tell(x[None, :], objective, measures, add_info)
        return channel


DECLARED_METHODS = (BOPElites,)
