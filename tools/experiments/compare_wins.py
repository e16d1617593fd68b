"""Per-bin head-to-head of one method against the others in a `gaitplan compare` output.

    python -m tools.experiments.compare_wins tools/experiments/compare_snake7 [MORE_DIRS] [--method boknn] [--at N]

Reads the runs' series (several DIRs: their methods together). For each other method: in how many bins the method's final mean best velocity is higher, and
in how many of those the 90 % intervals do not overlap; also the aggregate at a few budgets.
`--at N` compares at N evaluations instead of at the end (N a multiple of 25); `--methods`
picks and orders the methods; `--marks` sets the budgets of the aggregate table. `--leads`
prints which method's mean aggregate is the highest over which evaluation ranges; `--bins`
prints those bins' mean best velocity (± 90 % half-width) at the marks; `--gains` prints each
method's mean aggregate gain (m/s and %) over the last quarter; `--per-trial E1,E2` each trial's
aggregate at E1 and E2 evaluations, in trial order.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from gaitplan.compare.report import curves, mean_ci
from tools.experiments.comparison import complete_trials, read_runs


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dirs", type=Path, nargs="+", help="`gaitplan compare` output folders")
    parser.add_argument("--method", default="boknn")
    parser.add_argument("--at", type=int, default=None, help="evaluations (default: the last)")
    parser.add_argument("--methods", default="", help="comma-separated (default: all)")
    parser.add_argument("--marks", default="50,100,250,500,750", help="comma-separated budgets")
    parser.add_argument("--leads", action="store_true", help="ranges where each method leads")
    parser.add_argument("--bins", default="", help="comma-separated bins to tabulate")
    parser.add_argument("--gains", action="store_true", help="last-quarter gains")
    parser.add_argument("--per-trial", default="", help="E1,E2: each trial's aggregate at both")
    parser.add_argument("--complete", action="store_true", help="leave out runs short of --at")
    args = parser.parse_args()
    rows = read_runs(args.dirs, [m for m in args.methods.split(",") if m] or None)
    if args.at is not None:
        if args.at not in {r["evaluations"] for r in rows}:
            raise SystemExit(f"--at: no series point at {args.at} evaluations in {args.dirs[0]}")
        rows = [r for r in rows if r["evaluations"] <= args.at]
    if args.complete:
        rows = complete_trials(rows, args.at)
    n_bins = 1 + max(r["bin"] for r in rows)
    data = curves(rows, n_bins)
    evals, mine = data[args.method]
    m_mean, m_lo, m_hi = mean_ci(mine[:, -1, :])
    print(f"{args.method} vs each method, final ({evals[-1]} evaluations), {n_bins} bins:")
    print(
        "| other | bins where it is faster | of those, intervals apart | bins where other is faster"
        " | of those, apart | tied (same mean, e.g. both empty) |"
    )
    print("|---|---|---|---|---|---|")
    for other, (_, v) in data.items():
        if other == args.method:
            continue
        o_mean, o_lo, o_hi = mean_ci(v[:, -1, :])
        wins, losses = m_mean > o_mean, m_mean < o_mean
        print(
            f"| {other} | {wins.sum()} | {(wins & (m_lo > o_hi)).sum()} | {losses.sum()} | "
            f"{(losses & (o_lo > m_hi)).sum()} | {(~wins & ~losses).sum()} |"
        )
    print()
    wanted = [int(e) for e in args.marks.split(",") if e]
    marks = [e for e in wanted if e in set(evals) and e < evals[-1]]
    marks.append(int(evals[-1]))
    print("| method | " + " | ".join(f"aggregate @ {e}" for e in marks) + " |")
    print("|---|" + "---|" * len(marks))
    for method, (ev, v) in data.items():
        mean, lo, hi = mean_ci(v.sum(axis=2))
        cells = [
            f"{mean[list(ev).index(e)]:.2f} ± {(hi - lo)[list(ev).index(e)] / 2:.2f}" for e in marks
        ]
        print(f"| {method} | " + " | ".join(cells) + " |")
    best = np.array([v[:, -1, :].mean(axis=0) for _, v in data.values()])
    print()
    print(
        f"bins where {args.method} has the highest final mean: {(best.argmax(axis=0) == list(data).index(args.method)).sum()} of {n_bins}"
    )
    if args.leads:
        print()
        print(leads(data))
    for k in [int(b) for b in args.bins.split(",") if b]:
        print()
        print(f"| bin {k} | " + " | ".join(f"@ {e}" for e in marks) + " |")
        print("|---|" + "---|" * len(marks))
        for method, (ev, v) in data.items():
            mean, lo, hi = mean_ci(v[:, :, k])
            idx = [list(ev).index(e) for e in marks]
            cells = [f"{mean[i]:.3f} ± {(hi - lo)[i] / 2:.3f}" for i in idx]
            print(f"| {method} | " + " | ".join(cells) + " |")
    if args.per_trial:
        first, last = (int(e) for e in args.per_trial.split(","))
        print()
        for method, (ev, v) in data.items():
            agg = v.sum(axis=2)
            i, j = list(ev).index(first), list(ev).index(last)
            cells = ", ".join(
                f"t{k} {a:.2f} -> {b:.2f}" for k, (a, b) in enumerate(zip(agg[:, i], agg[:, j]))
            )
            print(f"{method} ({first} -> {last}): {cells}")
    if args.gains:
        print()
        for method, (ev, v) in data.items():
            agg = v.sum(axis=2).mean(axis=0)
            start = max(int(np.searchsorted(ev, 0.75 * ev[-1], side="right")) - 1, 0)
            gain = agg[-1] - agg[start]
            pct = f"{100 * gain / agg[start]:.1f} %" if agg[start] > 0 else "from 0"
            print(
                f"{method}: {ev[start]} -> {ev[-1]}: {agg[start]:.2f} -> {agg[-1]:.2f}, +{gain:.2f} ({pct})"
            )


def leads(data: dict) -> str:
    """Evaluation ranges over which each method's mean aggregate is the highest (ties: none)."""
    common = sorted(set.intersection(*(set(ev.tolist()) for ev, _ in data.values())))
    means = {m: dict(zip(ev.tolist(), v.sum(axis=2).mean(axis=0))) for m, (ev, v) in data.items()}
    segments: list[list] = []  # [leader, first evaluation, last evaluation]
    for e in common:
        values = {m: means[m][e] for m in data}
        top = max(values.values())
        leaders = [m for m, x in values.items() if x == top]
        leader = leaders[0] if len(leaders) == 1 else "tie"
        if segments and segments[-1][0] == leader:
            segments[-1][2] = e
        else:
            segments.append([leader, e, e])
    return "highest mean aggregate: " + "; ".join(f"{m} {a}-{b}" for m, a, b in segments)


if __name__ == "__main__":
    main()
