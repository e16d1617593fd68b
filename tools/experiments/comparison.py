"""Read committed `gaitplan compare` runs and rebuild their report (summary.md, compare.png, CSV).

    python -m tools.experiments.comparison --robot snake7 --methods mc,knn,bo,boknn,map-elites \
        --out /tmp/compare-snake7 tools/experiments/compare_snake7 [MORE_DIRS ...]

A comparison's raw data are its per-pair series, `DIR/runs/<method>-t<k>/best_per_bin.csv`
(best stable velocity per bin every 25 evaluations, written by the build). From them this writes
OUT/summary.md and OUT/compare.png exactly as `gaitplan compare` does (same functions, same
title), and with `--csv` the tidy best_per_bin.csv too. Several DIRs put the methods of several
experiments of one robot into one report; `--methods` names them in the report's order (the
order of the original `--methods`); `--at N` reports the experiment as it stood at N evaluations
(an earlier stage of an extended run), and `--complete` leaves out runs that stop short of it
(still under way when committed). The analysis scripts next to this one read runs through
`read_runs`.
"""

from __future__ import annotations

import argparse
import csv
import re
from pathlib import Path

from gaitplan.compare import plot, read_tidy_csv, summary_markdown, write_tidy_csv
from gaitplan.errors import InputError
from gaitplan.robots import get_robot

SERIES_FILE = "best_per_bin.csv"  # a run's series, as `gaitplan compare` leaves it
PAIR = re.compile(r"^(?P<method>.+)-t(?P<trial>\d+)$")
# The order the project's commands list the methods in; analysis scripts print in this order.
METHOD_ORDER = (
    "mc", "knn", "bo", "boknn", "map-elites", "boknn-transfer", "cma-mae", "bop-elites", "gp-elites"
)  # fmt: skip


def pairs_in(directory: Path) -> dict[str, list[int]]:
    """method -> sorted trial numbers of the runs under `directory/runs/`."""
    runs = Path(directory) / "runs"
    if not runs.is_dir():
        raise InputError(f"{runs}: no such folder (expected a `gaitplan compare` output)")
    found: dict[str, list[int]] = {}
    for run_dir in sorted(runs.iterdir()):
        match = PAIR.match(run_dir.name)
        if match and (run_dir / SERIES_FILE).exists():
            found.setdefault(match["method"], []).append(int(match["trial"]))
    if not found:
        raise InputError(f"{runs}: no <method>-t<k>/{SERIES_FILE} series")
    return {m: sorted(t) for m, t in found.items()}


def default_order(methods) -> list[str]:
    """`methods` in METHOD_ORDER, unknown ones after them alphabetically."""
    known = [m for m in METHOD_ORDER if m in methods]
    return known + sorted(set(methods) - set(known))


def read_runs(directories: list[Path], methods: list[str] | None = None) -> list[dict]:
    """Tidy rows (method, trial, evaluations, bin, best_velocity_m_s; '' = nothing yet).

    Rows come trial by trial, each trial in the order of `methods` (default METHOD_ORDER),
    as `gaitplan compare` lists them. A method found in two directories is an error. A `.csv`
    instead of a folder is read as a tidy CSV (what `gaitplan compare` wrote before; e.g. an
    old commit's, `git show COMMIT:PATH > old.csv`), filtered to `methods`.
    """
    if len(directories) == 1 and Path(directories[0]).suffix == ".csv":
        rows = read_tidy_csv(directories[0])
        keep = methods or default_order({r["method"] for r in rows})
        rows = [r for r in rows if r["method"] in keep]
        return sorted(rows, key=lambda r: (r["trial"], keep.index(r["method"])))
    where: dict[str, tuple[Path, list[int]]] = {}
    for directory in directories:
        for method, trials in pairs_in(directory).items():
            if method in where:
                raise InputError(f"{directory}: method {method!r} is also in {where[method][0]}")
            where[method] = (Path(directory), trials)
    methods = methods or default_order(where)
    for method in methods:
        if method not in where:
            raise InputError(
                f"--methods: no runs of {method!r} in {', '.join(map(str, directories))}"
            )
    rows = []
    for trial in sorted({t for m in methods for t in where[m][1]}):
        for method in methods:
            directory, trials = where[method]
            if trial not in trials:
                continue
            with (directory / "runs" / f"{method}-t{trial}" / SERIES_FILE).open() as f:
                for record in csv.DictReader(f):
                    for key, value in record.items():
                        if key.startswith("bin_"):
                            rows.append(
                                {
                                    "method": method,
                                    "trial": trial,
                                    "evaluations": int(record["evaluations"]),
                                    "bin": int(key[4:]),
                                    "best_velocity_m_s": value,
                                }
                            )
    return rows


def complete_trials(rows: list[dict], at: int | None = None) -> list[dict]:
    """`rows` of the (method, trial) pairs whose series reaches `at` evaluations (default: the
    longest series'); prints the pairs left out (a run still under way when the data were
    committed)."""
    reached: dict[tuple, int] = {}
    for r in rows:
        key = (r["method"], r["trial"])
        reached[key] = max(reached.get(key, 0), r["evaluations"])
    target = at if at is not None else max(reached.values())
    short = {key for key, n in reached.items() if n < target}
    for method, trial in sorted(short):
        print(f"left out {method}-t{trial}: {reached[(method, trial)]} of {target} evaluations")
    return [r for r in rows if (r["method"], r["trial"]) not in short]


def title_of(robot: str, rows: list[dict]) -> str:
    """The heading `gaitplan compare` gives its summary and figure."""
    methods = list(dict.fromkeys(r["method"] for r in rows))
    counts = {m: len({r["trial"] for r in rows if r["method"] == m}) for m in methods}
    budget = max(r["evaluations"] for r in rows)
    if len(set(counts.values())) == 1:
        trials = f"{counts[methods[0]]} trials"
    else:  # e.g. a method extended to a larger budget on some of its trials only
        trials = "trials " + ", ".join(f"{m} {n}" for m, n in counts.items())
    return f"{robot}: {', '.join(methods)}; {trials} x {budget} evaluations"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robot", required=True)
    parser.add_argument("--methods", required=True, help="comma-separated, in report order")
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--csv", action="store_true", help="also write the tidy best_per_bin.csv")
    parser.add_argument("--no-plot", action="store_true", help="skip compare.png")
    parser.add_argument("--at", type=int, help="cut the series at this many evaluations")
    parser.add_argument(
        "--complete",
        action="store_true",
        help="leave out trials whose series stops short of --at (or of the longest series)",
    )
    parser.add_argument("sources", type=Path, nargs="+", help="`gaitplan compare` output folders")
    args = parser.parse_args()
    spec = get_robot(args.robot)
    rows = read_runs(args.sources, [m.strip() for m in args.methods.split(",") if m.strip()])
    if args.at is not None:
        rows = [r for r in rows if r["evaluations"] <= args.at]
    if args.complete:
        rows = complete_trials(rows, args.at)
    title = title_of(spec.name, rows)
    args.out.mkdir(parents=True, exist_ok=True)
    if args.csv:
        write_tidy_csv(rows, args.out / "best_per_bin.csv")
    if not args.no_plot:
        labels = [spec.bin_label(k) for k in range(spec.n_bins)]
        plot(rows, spec.n_bins, labels, args.out / "compare.png", title)
    (args.out / "summary.md").write_text(summary_markdown(rows, spec.n_bins, title))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
