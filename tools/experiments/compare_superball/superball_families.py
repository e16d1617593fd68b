"""Which superball gait family each comparison run's in-bin gaits fall in.

    python -m tools.experiments.compare_superball.superball_families tools/experiments/compare_superball [MORE_DIRS] [--budget N]

superball's in-bin gaits split into two families (tools/experiments/compare_superball/README.md):
a fast one with the centre cable amplitude A_C near its upper bound and |Δφ| near π
(0.45–1.2 m/s), and a slow one with A_C near 0 (below ~0.37 m/s). Per method, this prints in
how many runs the first in-bin gait is in the fast family, in how many any in-bin gait is, and
at which evaluation each of those runs found its first fast in-bin gait (a run that started in
the slow family and found the fast one later shows a late index there).
Reads the run stores (`runs/METHOD-tK/run.sqlite`, not committed). `--libraries` reads the
runs' final libraries instead (committed packed for compare_superball, see pack_libraries.py)
and prints, per family, how many library gaits it holds, their velocity range and parameters;
with `--per-run`, each run's bins filled, QD score (m/s) and fast-family gaits.
"""

from __future__ import annotations

import argparse
import statistics
from pathlib import Path

from tools.experiments.compare_superball.first_hits import read_run
from tools.experiments.pack_libraries import read_libraries

FAST_MIN_A_C = 0.19  # of the 0.25 bound
FAST_MIN_ABS_DPHI_RAD = 1.9


def is_fast_family(params: list[float]) -> bool:
    """params in superball's order: nu, dphi, A_L, A_C, A_R."""
    return params[3] >= FAST_MIN_A_C and abs(params[1]) >= FAST_MIN_ABS_DPHI_RAD


def in_bin_params(store: Path, budget: int) -> list[tuple[int, list[float]]]:
    """(eval_index, parameters) of the in-bin gaits among a run's first `budget` asks, in ask
    order."""
    return [(i, params) for i, _, b, _, params in read_run(store, budget) if b is not None]


def library_families(experiments: list[Path]) -> None:
    """Print the families of every gait in the runs' final libraries (all runs pooled)."""
    gaits = [
        gait
        for experiment in experiments
        for library in read_libraries(experiment).values()
        for gait in library["gaits"]
    ]
    fast = [g for g in gaits if is_fast_family(g["params"])]
    slow = [g for g in gaits if not is_fast_family(g["params"])]
    print(f"{len(gaits)} library gaits in {', '.join(map(str, experiments))}")
    for name, family in (("fast", fast), ("slow", slow)):
        if not family:
            print(f"{name} family: none")
            continue
        v = [g["forward_velocity_m_s"] for g in family]
        medians = [statistics.median(g["params"][k] for g in family) for k in range(5)]
        print(
            f"{name} family: {len(family)} gaits, {min(v):.2f}-{max(v):.2f} m/s; "
            f"A_C {min(g['params'][3] for g in family):.3f}-{max(g['params'][3] for g in family):.3f}, "
            f"|dphi| {min(abs(g['params'][1]) for g in family):.2f}-"
            f"{max(abs(g['params'][1]) for g in family):.2f} rad; median (nu, dphi, A_L, A_C, A_R) "
            + ", ".join(f"{m:.2f}" for m in medians)
        )
    at_least = [g for g in gaits if g["forward_velocity_m_s"] >= 0.45]
    print(
        f"gaits >= 0.45 m/s: {len(at_least)}, of them in the fast family: "
        f"{sum(is_fast_family(g['params']) for g in at_least)}"
    )


def library_runs(experiments: list[Path]) -> None:
    """Print each run's final library: bins filled, QD score (sum of velocities, m/s) and how
    many of its gaits are in the fast family."""
    print("| run | bins filled | QD score m/s | fast-family gaits |")
    print("|---|---|---|---|")
    for experiment in experiments:
        for name, library in sorted(read_libraries(experiment).items()):
            gaits = library["gaits"]
            qd = sum(g["forward_velocity_m_s"] for g in gaits)
            fast = sum(is_fast_family(g["params"]) for g in gaits)
            print(f"| {name} | {len(gaits)} | {qd:.2f} | {fast} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("experiments", type=Path, nargs="+")
    parser.add_argument("--budget", type=int, default=10**9, help="default: every evaluation")
    parser.add_argument("--libraries", action="store_true", help="read the final libraries")
    parser.add_argument("--per-run", action="store_true", help="with --libraries: one row per run")
    args = parser.parse_args()
    if args.libraries and args.per_run:
        library_runs(args.experiments)
        return
    if args.libraries:
        library_families(args.experiments)
        return
    print(
        "| experiment | method | runs with an in-bin gait | first in-bin gait fast | any fast "
        "| evaluation of each run's first fast in-bin gait |"
    )
    print("|---|---|---|---|---|---|")
    for experiment in args.experiments:
        stores = sorted((experiment / "runs").glob("*-t*/run.sqlite"))
        if not stores:
            raise SystemExit(f"{experiment}/runs: no run.sqlite stores (run gaitplan compare)")
        methods: dict[str, list[list[tuple[int, list[float]]]]] = {}
        for store in stores:
            method = store.parent.name.rsplit("-t", 1)[0]
            methods.setdefault(method, []).append(in_bin_params(store, args.budget))
        for method, runs in methods.items():
            found = [run for run in runs if run]
            first = sum(is_fast_family(run[0][1]) for run in found)
            first_fast_or_none = (
                next((i for i, p in run if is_fast_family(p)), None) for run in found
            )
            first_fast = [i for i in first_fast_or_none if i is not None]
            print(
                f"| {experiment} | {method} | {len(found)} of {len(runs)} | {first} "
                f"| {len(first_fast)} | {', '.join(map(str, sorted(first_fast))) or '–'} |"
            )


if __name__ == "__main__":
    main()
