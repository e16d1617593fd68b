"""The cross-execution table: each library planned and executed in each world, from the raw CSVs.

    python -m tools.experiments.world_transfer.summary tools/experiments/world_transfer/cross_*.csv

One row per (library, world): runs, executed successes, collisions, planner statuses, mean plan
duration (s) and mean and max final distance to the goal disc (m) over the runs with a plan,
mean nodes expanded and physics propagations over all runs (load-free, but a run that hit the
time limit stopped where the load left it), mean planning wall time (s, on the shared machine).
"""

from __future__ import annotations

import argparse

import pandas as pd


def main(paths: list[str]) -> None:
    frame = pd.concat([pd.read_csv(p) for p in paths], ignore_index=True)
    print("| library learned in | executed in | runs | reached goal | collided | planner status | mean plan duration (s) | final distance mean / max (m) | mean nodes | mean propagations | mean wall (s) |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for (library, world), g in frame.groupby(["library_world", "world"], sort=False):
        statuses = ", ".join(f"{n} {s}" for s, n in g["status"].value_counts().items())
        planned = g[g["plan_gaits"] > 0]
        print(f"| {library} | {world} | {len(g)} | {int(g['reached_goal'].sum())}/{len(g)} | "
              f"{int(g['collided'].sum())} | {statuses} | {planned['plan_duration_s'].mean():.1f} | "
              f"{planned['final_distance_m'].mean():.2f} / {planned['final_distance_m'].max():.2f} | "
              f"{g['nodes_expanded'].mean():.0f} | {g['physics_propagations'].mean():.0f} | "
              f"{g['wall_time_s'].mean():.0f} |")  # fmt: skip


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv", nargs="+")
    main(parser.parse_args().csv)
