"""GP-Elites variants, paired with the comparison's gp-elites trials (same run seeds).

    python -m tools.experiments.compare_qd.gp_variants --robot superball --variant no-family-search \
        --trials 0,1,2,3 --budget 1000 --out tools/experiments/compare_qd/superball_variants

Each trial k runs gp-elites with the variant's `GPElitesOptions` and the run seed of pair
`gp-elites-t<k>` of the comparison's `compare --methods gp-elites --seed 0` (k), one worker,
into OUT/<variant>/runs/gp-elites-t<k> (resumable, like a compare pair). A variant and the default then share every ask up to the first one where the
variant's rule differs, so a small number of trials compares them. Prints, per trial, the
first in-bin evaluation and the QD score at the budget, next to the comparison's
(`--baseline`, default tools/experiments/compare_qd/ROBOT).
"""

from __future__ import annotations

import argparse
import csv
import sqlite3
from pathlib import Path

from gaitplan.learn import BuildSession, EvaluatorFactory, make_executor
from gaitplan.learn.gp_elites import GPElitesOptions
from gaitplan.learn.loop import SERIES_FILE
from gaitplan.learn.store import DB_NAME

VARIANTS = {
    "default": GPElitesOptions(),
    "no-family-search": GPElitesOptions(explore_every=0),
}


def pair_seed(trial: int) -> int:
    """The run seed of gp-elites-t<trial> in the committed comparison's commands (both robots;
    before GP-Elites v2 the superball pairs had 2·trial + 1, see the README)."""
    return trial


def first_in_bin_and_qd(run_dir: Path, budget: int) -> tuple[str, str]:
    first = "-"
    if (run_dir / DB_NAME).exists():
        with sqlite3.connect(run_dir / DB_NAME) as db:
            (value,) = db.execute(
                "select min(eval_index) from evaluations where bin is not null and eval_index < ?",
                (budget,),
            ).fetchone()
        first = "none" if value is None else str(value)
    qd = "-"
    if (run_dir / SERIES_FILE).exists():
        with (run_dir / SERIES_FILE).open() as f:
            rows = [r for r in csv.DictReader(f) if int(r["evaluations"]) <= budget]
        if rows:
            bins = [v for k, v in rows[-1].items() if k.startswith("bin_")]
            qd = f"{sum(float(v) for v in bins if v):.2f}"
    return first, qd


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robot", default="superball")
    parser.add_argument("--variant", choices=sorted(VARIANTS), required=True)
    parser.add_argument("--trials", default="0,1,2,3", help="comma-separated trial numbers")
    parser.add_argument("--budget", type=int, default=1000)
    parser.add_argument("--out", required=True)
    parser.add_argument("--baseline", default=None)
    parser.add_argument("--report", action="store_true", help="only print the table")
    args = parser.parse_args()
    trials = [int(t) for t in args.trials.split(",")]
    out = Path(args.out) / args.variant / "runs"
    baseline = Path(args.baseline or f"tools/experiments/compare_qd/{args.robot}") / "runs"
    if not args.report:
        with make_executor("local", EvaluatorFactory(args.robot), 1) as pool:
            for t in trials:
                with BuildSession.open(
                    out / f"gp-elites-t{t}", args.robot, "gp-elites", args.budget,
                    seed=pair_seed(t), options=VARIANTS[args.variant], executor=pool,
                ) as session:  # fmt: skip
                    if not session.finished:
                        session.run()
    print(
        f"| trial | {args.variant}: first in-bin | QD @ {args.budget} | default: first in-bin | QD |"
    )
    print("|---|---|---|---|---|")
    for t in trials:
        mine = first_in_bin_and_qd(out / f"gp-elites-t{t}", args.budget)
        base = first_in_bin_and_qd(baseline / f"gp-elites-t{t}", args.budget)
        print(f"| {t} | {mine[0]} | {mine[1]} | {base[0]} | {base[1]} |")


if __name__ == "__main__":
    main()
