"""Put several `gaitplan compare` outputs of one robot into the same tables and figure.

    python tools/merge_compare.py --robot snake7 --out DIR SRC_DIR [SRC_DIR ...]

Reads each SRC_DIR's best_per_bin.csv (a method may appear in only one of them) and writes
DIR/best_per_bin.csv, DIR/compare.png and DIR/summary.md exactly as `gaitplan compare` does.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from gaitplan.compare import plot, read_tidy_csv, summary_markdown, write_tidy_csv
from gaitplan.errors import InputError
from gaitplan.robots import get_robot


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robot", required=True)
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("sources", type=Path, nargs="+")
    args = parser.parse_args()
    spec = get_robot(args.robot)
    rows, seen = [], {}
    for src in args.sources:
        src_rows = read_tidy_csv(src / "best_per_bin.csv")
        for method in {r["method"] for r in src_rows}:
            if method in seen:
                raise InputError(f"{src}: method {method!r} is also in {seen[method]}")
            seen[method] = src
        rows += src_rows
    methods = list(dict.fromkeys(r["method"] for r in rows))
    trials = max(r["trial"] for r in rows) + 1
    budget = max(r["evaluations"] for r in rows)
    title = f"{spec.name}: {', '.join(methods)}; {trials} trials x {budget} evaluations"
    args.out.mkdir(parents=True, exist_ok=True)
    write_tidy_csv(rows, args.out / "best_per_bin.csv")
    plot(rows, spec.n_bins, spec.yaw_rate_bin_edges_deg_s, args.out / "compare.png", title)
    (args.out / "summary.md").write_text(summary_markdown(rows, spec.n_bins, title))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
