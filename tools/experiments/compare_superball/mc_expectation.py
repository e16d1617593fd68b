"""Expected QD score of Monte Carlo sampling after N evaluations, from a sparsity study's samples.

    python -m tools.experiments.compare_superball.mc_expectation tools/experiments/superball_sparsity/samples.csv \
        [--compare tools/experiments/compare_superball] [--budgets 250,500,1000,...]

A sparsity study (`gaitplan sample`) draws uniform samples, which is what MC does. For each bin,
with its stable in-bin samples' velocities sorted v_1 >= v_2 >= ... out of n samples, the best
of N uniform draws is at least v_k with probability 1 - (1 - k/n)^N, so
E[best] = sum_k (v_k - v_{k+1}) (1 - (1 - k/n)^N) (v_{K+1} = 0: an empty bin counts 0). Summed
over bins this is MC's expected QD score. It is exact for the empirical distribution; beyond
N ~ n it can only approach the study's own best per bin, so it understates how far MC's curve
keeps rising. With `--compare`, the measured MC rows of a `gaitplan compare` CSV (mean ± 90 %
interval over trials) are printed beside it at the budgets that experiment recorded.
"""

from __future__ import annotations

import argparse
from collections import defaultdict
from pathlib import Path

import numpy as np

from gaitplan.compare import mean_ci
from gaitplan.compare.report import curves
from gaitplan.errors import InputError
from gaitplan.evaluate.sampling import read_samples
from tools.experiments.comparison import read_runs

DEFAULT_BUDGETS = (250, 500, 1000, 1250, 2000, 3000, 5000, 10000, 20000)


def in_bin_velocities(samples_csv: Path) -> tuple[int, dict[int, np.ndarray]]:
    """(number of samples, bin -> stable in-bin forward velocities in m/s, fastest first)."""
    rows = read_samples(samples_csv)
    if not rows:
        raise InputError(f"{samples_csv}: no samples")
    missing = {"stable", "bin", "forward_velocity_m_s"} - set(rows[0])
    if missing:
        raise InputError(f"{samples_csv}: missing column(s) {', '.join(sorted(missing))}")
    by_bin: dict[int, list[float]] = defaultdict(list)
    for row in rows:
        if row["stable"] == "1" and row["bin"] != "":
            by_bin[int(float(row["bin"]))].append(float(row["forward_velocity_m_s"]))
    return len(rows), {b: np.sort(v)[::-1] for b, v in sorted(by_bin.items())}


def expected_best(velocities: np.ndarray, n_samples: int, n_draws: int) -> float:
    """E[max of n_draws uniform draws] in one bin (0 when no draw is stable in it)."""
    steps = velocities - np.append(velocities[1:], 0.0)
    k = np.arange(1, len(velocities) + 1)
    return float(np.sum(steps * (1.0 - (1.0 - k / n_samples) ** n_draws)))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("samples", type=Path, help="a sparsity study's samples.csv")
    parser.add_argument("--compare", type=Path, help="a `gaitplan compare` output directory")
    parser.add_argument("--budgets", default=",".join(map(str, DEFAULT_BUDGETS)))
    args = parser.parse_args()
    try:
        budgets = [int(b) for b in args.budgets.split(",")]
    except ValueError:
        raise InputError(
            f"--budgets: expected comma-separated integers, got {args.budgets!r}"
        ) from None
    n, by_bin = in_bin_velocities(args.samples)
    measured = {}
    if args.compare is not None:
        rows = [r for r in read_runs([args.compare]) if r["method"] == "mc"]
        if not rows:
            raise InputError(f"{args.compare}/runs: no 'mc' runs")
        n_bins = max(r["bin"] for r in rows) + 1
        evals, v = curves(rows, n_bins)["mc"]
        mean, lo, hi = mean_ci(v.sum(axis=2))
        measured = {int(e): (m, (h - low) / 2) for e, m, low, h in zip(evals, mean, lo, hi)}
    counts = ", ".join(f"bin {b}: {len(v)}" for b, v in by_bin.items())
    print(f"{n} uniform samples, stable in a bin: {counts}")
    print("\n| evaluations | expected MC QD score (m/s) | measured MC (compare) |")
    print("|---|---|---|")
    for budget in budgets:
        expected = sum(expected_best(v, n, budget) for v in by_bin.values())
        got = f"{measured[budget][0]:.2f} ± {measured[budget][1]:.2f}" if budget in measured else ""
        print(f"| {budget} | {expected:.2f} | {got} |")
    best = sum(float(v[0]) for v in by_bin.values())
    print(f"\nthe study's own best per bin, summed (the estimate's ceiling): {best:.2f} m/s")


if __name__ == "__main__":
    main()
