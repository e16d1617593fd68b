"""Every evaluation of a build, in ask order, as a CSV (the study's raw data; run stores are not
committed).

    python -m tools.experiments.world_transfer.export runs/world_transfer/boknn_moon \
        tools/experiments/world_transfer/evaluations/superball_moon.csv

Columns: eval_index, the robot's parameters by name, forward_velocity_m_s, yaw_rate_deg_s,
yaw_rate_spread_deg_s (the stability test's spread), stable, bin ("" when in none), tipped.
"""

from __future__ import annotations

import argparse
import csv
import json
import sqlite3
from pathlib import Path

from gaitplan.robots import get_robot


def export(run_dir: Path, out: Path) -> int:
    with sqlite3.connect(f"file:{run_dir / 'run.sqlite'}?mode=ro", uri=True) as db:
        (robot,) = db.execute("SELECT value FROM meta WHERE key = 'robot'").fetchone()
        rows = db.execute(
            "SELECT eval_index, params, outcome, stable, bin FROM evaluations ORDER BY eval_index"
        ).fetchall()
    names = get_robot(json.loads(robot)).param_names
    out.parent.mkdir(parents=True, exist_ok=True)
    with out.open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["eval_index", *names, "forward_velocity_m_s", "yaw_rate_deg_s",
                         "yaw_rate_spread_deg_s", "stable", "bin", "tipped"])  # fmt: skip
        for index, params, outcome, stable, b in rows:
            o = json.loads(outcome)
            writer.writerow([index, *(f"{p:.6g}" for p in json.loads(params)),
                             f"{o['forward_velocity_m_s']:.5f}", f"{o['yaw_rate_deg_s']:.4f}",
                             f"{o['yaw_rate_spread_deg_s']:.4f}", stable, "" if b is None else b,
                             int(o["tipped"])])  # fmt: skip
    return len(rows)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir", type=Path)
    parser.add_argument("out", type=Path)
    args = parser.parse_args()
    print(f"{args.out}: {export(args.run_dir, args.out)} evaluations")
