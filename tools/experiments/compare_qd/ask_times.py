"""Optimizer time per ask of a one-worker build, from its run store.

    python -m tools.experiments.compare_qd.ask_times RUN_DIR [--from N]

With one worker the driver asks evaluation i+1 right after evaluation i came back, so the gap
between i's finish and i+1's submission is the tell of i plus the ask of i+1 (plus a store
write, milliseconds). Prints evaluations stored, the gaps' median/max and the per-evaluation
list from evaluation N on (default: all), in seconds of wall time, and their total as a share
of the run's wall time (first submission to last finish: the one-worker optimizer share).
"""

from __future__ import annotations

import argparse
import sqlite3
from pathlib import Path

import numpy as np


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir", type=Path)
    parser.add_argument("--from", dest="start", type=int, default=0)
    args = parser.parse_args()
    with sqlite3.connect(args.run_dir / "run.sqlite") as db:
        rows = db.execute(
            "SELECT eval_index, submitted_at, finished_at FROM evaluations ORDER BY eval_index"
        ).fetchall()
    gaps = [(b[0], b[1] - a[2]) for a, b in zip(rows, rows[1:]) if b[0] >= args.start]
    seconds = np.array([g for _, g in gaps])
    wall = rows[-1][2] - rows[0][1]
    print(f"{len(rows)} evaluations stored over {wall:.0f} s of wall time")
    if len(seconds):
        print(
            f"tell + ask from evaluation {args.start}: median {np.median(seconds):.2f} s, "
            f"max {seconds.max():.2f} s over {len(seconds)} asks; total {seconds.sum():.1f} s "
            f"= {100 * seconds.sum() / wall:.1f} % of the wall time"
        )
        print(" ".join(f"{i}:{g:.2f}" for i, g in gaps))


if __name__ == "__main__":
    main()
