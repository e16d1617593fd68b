"""CMA-MAE pilots on SUPERball: is `gaitplan.learn.cma_mae` as configured fair there?

    python -m tools.experiments.compare_qd.cma_mae_variants --variant elite-start \
        --trials 0,1,2 --budget 1000 --out tools/experiments/compare_qd/cma_mae_variants

Why a variant: with every gait of a generation unstable or out of the bins (objective -1 m/s,
below `threshold_min`), the improvement ranking gives the whole generation the same value,
pyribs' CMA-ES stops on flat fitness and the "basic" rule restarts the emitter — at the box
centre while the archive is empty (cma_mae.py), at a random elite with σ0 = 0.3 afterwards. On
SUPERball (0.28 % of the box stable and in a bin) nearly every generation is infeasible, so the
emitters never adapt: they resample N(centre or elite, 0.3²) generation after generation.
pyribs' CMA-MAE tutorial (sphere benchmark: 15 emitters, archive learning rate 0.01 "from the
CMA-MAE paper", threshold_min 0 = the lowest objective, "imp" ranking, "mu" selection, "basic"
restarts) is on a domain where every solution has an objective and a measure, so it never
meets a generation with nothing to rank.

Variant `elite-start`: uniform asks while the archive is empty (what MAP-Elites does), then the
three emitters start at the first elite (a feasible x0) with σ0 = 0.1 (MAP-Elites' mutation
scale, `gaitplan.learn.archive.MUTATION_SIGMA`); everything else as `cma-mae` (λ, α = 0.1,
threshold_min 0, "imp" ranking, "mu" selection, "basic" restarts, which now go to random elites).

Each trial k runs with the run seed of the comparison's `cma-mae-t<k>` on SUPERball (0 + 2·k,
its two-method command), one worker, into OUT/<variant>/runs/cma-mae-t<k> (the series
`best_per_bin.csv` is the raw data; the store is not committed). Prints, per trial, the QD score
at the budget next to the comparison's pair's.
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

import numpy as np

from gaitplan.learn import BuildSession, EvaluatorFactory, make_executor, register_method
from gaitplan.learn.archive import MUTATION_SIGMA, run_seed
from gaitplan.learn.candidates import uniform_candidates
from gaitplan.learn.cma_mae import CMAMAE
from gaitplan.learn.loop import SERIES_FILE

ROBOT = "superball"


class EliteStartCMAMAE(CMAMAE):
    """`cma-mae` whose emitters wait for the first elite, then start there with σ0 = 0.1."""

    name = "cma-mae-elite-start"
    summary = "cma-mae started at the first elite"

    def __init__(self, spec, options=None, seed=0):
        super().__init__(spec, options, seed)
        self._seed = seed
        self._started = False

    def _start(self) -> None:
        from ribs.emitters import EvolutionStrategyEmitter

        x0 = self.archive.data("solution")[0]
        self.emitters = [
            EvolutionStrategyEmitter(
                self.archive,
                x0=x0,
                sigma0=MUTATION_SIGMA,
                ranker="imp",
                selection_rule="mu",
                restart_rule="basic",
                bounds=[(0.0, 1.0)] * self.box.dim,
                batch_size=self.batch_size,
                seed=run_seed(self._seed, 21, e),
            )
            for e in range(len(self.emitters))
        ]
        generation = type(self.generations[0])  # cma_mae's generation record
        self.generations = [generation(e.ask()) for e in self.emitters]
        self.n_told = [0] * len(self.emitters)
        self._started = True

    def _ask_unit(self, node, rng):
        if not self._started:
            return uniform_candidates(rng, 1, self.box.dim)[0]
        return super()._ask_unit(node, rng)

    def tell(self, params, outcome):
        channel = super().tell(params, outcome)
        if not self._started and not self.archive.empty:
            self._start()  # on a tell, so a replay of the tells rebuilds the same emitters
        return channel


VARIANTS = {"elite-start": EliteStartCMAMAE}


def pair_seed(trial: int) -> int:
    """The run seed of cma-mae-t<trial> in the SUPERball comparison (two methods, index 0)."""
    return 2 * trial


def qd_at(run_dir: Path, budget: int) -> str:
    path = run_dir / SERIES_FILE
    if not path.exists():
        return "-"
    with path.open() as f:
        rows = [r for r in csv.DictReader(f) if int(r["evaluations"]) <= budget]
    if not rows:
        return "-"
    return f"{sum(float(v) for k, v in rows[-1].items() if k.startswith('bin_') and v):.2f}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--variant", choices=sorted(VARIANTS), required=True)
    parser.add_argument("--trials", default="0,1,2", help="comma-separated trial numbers")
    parser.add_argument("--budget", type=int, default=1000)
    parser.add_argument("--out", required=True)
    parser.add_argument("--report", action="store_true", help="only print the table")
    args = parser.parse_args()
    trials = [int(t) for t in args.trials.split(",")]
    name = f"cma-mae-{args.variant}"
    register_method(VARIANTS[args.variant])  # this process only: the store records the name
    out = Path(args.out) / args.variant / "runs"
    baseline = Path("tools/experiments/compare_qd") / ROBOT / "runs"
    if not args.report:
        with make_executor("local", EvaluatorFactory(ROBOT), 1) as pool:
            for t in trials:
                with BuildSession.open(
                    out / f"cma-mae-t{t}", ROBOT, name, args.budget,
                    seed=pair_seed(t), executor=pool,
                ) as session:  # fmt: skip
                    if not session.finished:
                        session.run()
    print(f"| trial | {args.variant}: QD @ {args.budget} | cma-mae (comparison): QD |")
    print("|---|---|---|")
    qd = []
    for t in trials:
        mine = qd_at(out / f"cma-mae-t{t}", args.budget)
        qd.append(mine)
        print(f"| {t} | {mine} | {qd_at(baseline / f'cma-mae-t{t}', args.budget)} |")
    values = [float(v) for v in qd if v != "-"]
    if values:
        print(f"mean {np.mean(values):.2f} over {len(values)} trials")


if __name__ == "__main__":
    main()
