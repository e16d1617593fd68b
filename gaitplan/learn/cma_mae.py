"""CMA-MAE (Fontaine & Nikolaidis 2023) as a library-building method, backed by pyribs.

pyribs' `EvolutionStrategyEmitter`s (CMA-ES, improvement ranking, "mu" selection, basic
restarts) on a `GridArchive` with an archive learning rate, one cell per yaw-rate bin (the
measure of `gaitplan.learn.archive.bin_measure`), objective = forward velocity (m/s) of a stable
in-bin gait. Settings, for our 5–9-D unit box and about 1,000 evaluations:

- `N_EMITTERS` = 3 emitters of the CMA-ES default population λ = 4 + ⌊3 ln n⌋ (8 for
  superball's 5 parameters, 10 for snake7's 9). The paper (and pyribs' CMA-MAE tutorial) runs
  15 emitters × 36 for 10⁴–10⁵-evaluation budgets; at 1,000 that would be under two
  generations per emitter. With 3 × λ each emitter gets 30–40 generations, and three
  emitters keep more than one worker busy without waiting for a generation to finish.
- `SIGMA0` = 0.3 of the unit cube: Hansen's recommendation (the CMA-ES tutorial and the `cma`
  package docs) of about a quarter to a third of the search interval; x0 = the box centre.
- `LEARNING_RATE` α = 0.1, `threshold_min` = 0 m/s (the paper: threshold_min = the lowest
  objective; stable gaits move forward at ≥ 0.1 m/s). The paper's α = 0.01 anneals a cell
  over ~100 improvements, about a fifth of the improvements a cell sees in its budgets; our
  cells see tens (1,000 evaluations over 9–15 cells, a third of them stable), so the same
  fraction is ~1/α = 10. α = 1 would be CMA-ME, α = 0 CMA-ES on velocity alone.
- Unstable or out-of-bin gaits are told with objective -1 m/s (below threshold_min): never
  added, ranked last. An emitter whose CMA-ES stops before the archive has any elite (superball:
  0.3 % of uniform gaits are stable and in a bin) restarts at x0, where pyribs 0.12's restart
  (a random elite) would raise.

Asynchronous on the loop's workers, and replay-safe: every emitter asks a whole generation at
once (its own seeded generator), the loop is handed that generation's solutions one at a time
(from the emitter with the fewest tells and outstanding members, so emitters take turns), and
an emitter is told its generation — in the order it asked it — once every member is back;
then it asks the next one. Everything that
changes state happens on a tell, so replaying the stored tells into a fresh optimiser gives
the same emitters, and a resumed run re-asks what was in flight. When every handed-out member
is still running (more workers than members left), the loop gets a MAP-Elites step instead (a
Gaussian mutation, σ = 0.1, of an elite drawn with the evaluation's own generator), added to
the archive but to no emitter.
"""

from __future__ import annotations

import math

import numpy as np

from gaitplan.evaluate.outcome import GaitOutcome
from gaitplan.learn.archive import MUTATION_SIGMA, bin_measure, grid_archive, run_seed
from gaitplan.learn.candidates import uniform_candidates
from gaitplan.learn.optimizer import MethodOptions, Optimizer
from gaitplan.robots.spec import RobotSpec

N_EMITTERS = 3
SIGMA0 = 0.3  # of the unit cube
LEARNING_RATE = 0.1
THRESHOLD_MIN_M_S = 0.0
INFEASIBLE_M_S = -1.0  # objective told for unstable / out-of-bin gaits
MATCH_TOL = 1e-9  # a told unit point is a generation member if it is this close


def population_size(dim: int) -> int:
    """CMA-ES default λ = 4 + ⌊3 ln n⌋ for an n-dimensional search space."""
    return 4 + math.floor(3 * math.log(dim))


class _Generation:
    """One emitter's current generation: its asked solutions ``(λ, dim)`` and what came back."""

    def __init__(self, solutions: np.ndarray):
        self.solutions = solutions
        self.objective = np.full(len(solutions), np.nan)
        self.measures = np.full((len(solutions), 1), np.nan)
        self.told = np.zeros(len(solutions), dtype=bool)
        self.handed = np.zeros(len(solutions), dtype=bool)  # this session only

    def member(self, x_unit: np.ndarray) -> int | None:
        """Index of the untold member at `x_unit`, or None."""
        distance = np.abs(self.solutions - x_unit).max(axis=1)
        distance[self.told] = np.inf
        i = int(np.argmin(distance))
        return i if distance[i] <= MATCH_TOL else None

    @property
    def outstanding(self) -> int:
        """Members handed out (this session) and not told yet."""
        return int((self.handed & ~self.told).sum())

    @property
    def complete(self) -> bool:
        return bool(self.told.all())


class CMAMAE(Optimizer):
    name = "cma-mae"
    summary = "pyribs' CMA-MAE: CMA-ES emitters on an annealed archive (gaitplan[qd])"

    def __init__(self, spec: RobotSpec, options: MethodOptions | None = None, seed: int = 0):
        super().__init__(spec, options, seed)
        self.archive = grid_archive(
            spec,
            self.name,
            seed=run_seed(seed, 20),
            learning_rate=LEARNING_RATE,
            threshold_min=THRESHOLD_MIN_M_S,
        )  # raises the one-line InputError first when pyribs is missing
        from ribs.emitters import EvolutionStrategyEmitter

        self.batch_size = population_size(self.box.dim)
        self.emitters = [
            EvolutionStrategyEmitter(
                self.archive,
                x0=np.full(self.box.dim, 0.5),
                sigma0=SIGMA0,
                ranker="imp",
                selection_rule="mu",
                restart_rule="basic",
                bounds=[(0.0, 1.0)] * self.box.dim,
                batch_size=self.batch_size,
                seed=run_seed(seed, 21, e),
            )
            for e in range(N_EMITTERS)
        ]
        self.generations = [_Generation(e.ask()) for e in self.emitters]
        self.n_told = [0] * N_EMITTERS

    def _ask_unit(self, node, rng):
        open_ = [e for e, g in enumerate(self.generations) if not (g.handed | g.told).all()]
        if not open_:
            return self._mutate_elite(rng)
        e = min(open_, key=lambda e: (self.n_told[e] + self.generations[e].outstanding, e))
        g = self.generations[e]
        i = int(np.flatnonzero(~(g.handed | g.told))[0])
        g.handed[i] = True
        return g.solutions[i].copy()

    def _mutate_elite(self, rng: np.random.Generator) -> np.ndarray:
        if self.archive.empty:
            return uniform_candidates(rng, 1, self.box.dim)[0]
        elites = self.archive.data("solution")
        parent = elites[rng.integers(len(elites))]
        return np.clip(parent + rng.normal(0.0, MUTATION_SIGMA, self.box.dim), 0.0, 1.0)

    def objective_and_measure(self, outcome: GaitOutcome) -> tuple[float, float]:
        """What the archive is told: (velocity m/s or INFEASIBLE_M_S, bin-axis position)."""
        feasible = outcome.stable and outcome.bin is not None
        velocity = outcome.forward_velocity_m_s if feasible else INFEASIBLE_M_S
        return velocity, bin_measure(
            self.spec, outcome.yaw_rate_deg_s, outcome.forward_velocity_m_s
        )

    def tell(self, params: np.ndarray, outcome: GaitOutcome) -> int:
        channel = super().tell(params, outcome)
        x = self.box.to_unit(params)
        objective, measure = self.objective_and_measure(outcome)
        for e, g in enumerate(self.generations):
            i = g.member(x)
            if i is None:
                continue
            g.objective[i], g.measures[i, 0], g.told[i] = objective, measure, True
            self.n_told[e] += 1
            if g.complete:
                self._tell_generation(e)
            return channel
        self.archive.add(x[None, :], np.array([objective]), np.array([[measure]]))
        return channel

    def _tell_generation(self, e: int) -> None:
        g = self.generations[e]
        emitter = self.emitters[e]
        add_info = self.archive.add(g.solutions, g.objective, g.measures)
        try:
            emitter.tell(g.solutions, g.objective, g.measures, add_info)
        except IndexError:  # pyribs restarts from a random elite, and there is none yet
            emitter._opt.reset(emitter.x0)
            emitter._ranker.reset(emitter, self.archive)
            emitter._restarts += 1
        self.generations[e] = _Generation(emitter.ask())


DECLARED_METHODS = (CMAMAE,)
