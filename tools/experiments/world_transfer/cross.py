"""Cross-execution: plan and execute one library on a set of goals (default: the eight SUPERball
ring goals) in each world.

    python -m tools.experiments.world_transfer.cross LIBRARY.json --worlds earth,moon,mars \
        --time-limit 120 --out tools/experiments/world_transfer/cross_LIBWORLD.csv \
        [--goals scenarios/goal1.yaml,...]

Each (world, goal) is the goal's scenario file with its `world:` set to the world, solved by
the scenario's planner (informed A*, seed 0, grid heuristic weight 2.5) with LIBRARY,
`allow_world_mismatch` where the library was learned elsewhere (as `gaitplan solve
--allow-world-mismatch`), and executed in MuJoCo in that world. One CSV row per run, appended as it finishes; a re-run skips the rows already
there (resume). Counts (nodes, propagations) are load-free; `wall_time_s` is not.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
from pathlib import Path

from gaitplan import api
from gaitplan.library import load_library
from gaitplan.plan import load_scenario
from gaitplan.robots import get_robot
from gaitplan.worlds import resolve_world

GOALS = [f"scenarios/superball/goal{k}.yaml" for k in range(1, 9)]
COLUMNS = (
    "library", "library_world", "world", "goal", "world_mismatch", "status", "reached_goal",
    "collided", "tipped", "plan_gaits", "plan_duration_s", "final_distance_m", "min_distance_m",
    "nodes_expanded", "physics_propagations", "time_limit_s", "wall_time_s",
)  # fmt: skip


def run(
    library: Path,
    worlds: list[str],
    time_limit_s: float,
    out: Path,
    goals: list[str],
    heuristic_weight: float = 2.5,
) -> None:
    robot = load_scenario(goals[0]).robot
    loaded = load_library(library, get_robot(robot))
    if not loaded.gaits:
        print(f"{library}: holds no gaits (0 bins filled): nothing to plan or execute, no CSV")
        return
    learned_in = loaded.learned_in
    done = set()
    if out.exists():
        done = {(r["world"], r["goal"]) for r in csv.DictReader(out.open())}
    else:
        with out.open("w", newline="") as f:
            csv.DictWriter(f, fieldnames=COLUMNS).writeheader()
    for world_name in worlds:
        world = resolve_world(world_name)
        for goal in goals:
            scenario = dataclasses.replace(load_scenario(goal), world=world)
            if (world.name, scenario.name) in done:
                continue
            mismatch = learned_in.world_hash() != world.world_hash()
            result = api.solve(
                scenario,
                library=library,
                time_limit_s=time_limit_s,
                heuristic_weight=heuristic_weight,
                allow_world_mismatch=True,
            ).result
            ex = result.executed
            row = {
                "library": library.stem,
                "library_world": learned_in.name,
                "world": world.name,
                "goal": scenario.name,
                "world_mismatch": result.world_mismatch is not None,
                "status": result.status,
                "reached_goal": result.reached_goal,
                "collided": ex is not None and ex.collided,
                "tipped": ex is not None and ex.tipped,
                "plan_gaits": len(result.plan),
                "plan_duration_s": round(sum(d for _, d in result.plan), 3),
                "final_distance_m": "" if ex is None else round(ex.final_distance_m, 4),
                "min_distance_m": "" if ex is None else round(ex.min_distance_m, 4),
                "nodes_expanded": result.nodes_expanded,
                "physics_propagations": result.physics_propagations,
                "time_limit_s": time_limit_s,
                "wall_time_s": round(result.wall_time_s, 1),
            }
            assert row["world_mismatch"] == mismatch
            with out.open("a", newline="") as f:
                csv.DictWriter(f, fieldnames=COLUMNS).writerow(row)
            print(
                f"{library.stem} in {world.name} {scenario.name}: {result.status} "
                f"reached={result.reached_goal} {row['plan_duration_s']} s plan, "
                f"final {row['final_distance_m']} m, {result.nodes_expanded} nodes, "
                f"{result.wall_time_s:.0f} s wall",
                flush=True,
            )


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("library", type=Path)
    parser.add_argument("--worlds", default="earth,moon,mars")
    parser.add_argument("--time-limit", type=float, default=120.0)
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--goals", default=",".join(GOALS), help="Comma list of scenario files.")
    # 2.5: the grid heuristic's default when this study ran (gaitplan's default is 2.0 since 6a25ccc)
    parser.add_argument("--heuristic-weight", type=float, default=2.5)
    args = parser.parse_args()
    run(args.library, args.worlds.split(","), args.time_limit, args.out, args.goals.split(","),
        args.heuristic_weight)  # fmt: skip
