"""Builder overhead: how much of a build's wall time is not simulation.

    python tools/bench_builder.py [--robot snake7] [--method boknn] [--budget 1000] [--workers 2]

(--method is any of gaitplan.learn.METHODS: map-elites, cma-mae, bop-elites, gp-elites, ...)

Runs a real build (local process pool) in a temporary run directory and splits the driver's
wall time into: waiting for the workers (simulation), optimizer (ask + tell: GP/kNN fitting,
candidate generation, acquisition) and scheduling (store writes, hand-off, progress, series).
The last line is `optimizer share: X.X%` = (optimizer + scheduling) / wall (target <= 10 %).
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

from gaitplan.learn import BuildSettings, EvaluatorFactory, LocalExecutor, run_build, start_run


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robot", default="snake7")
    parser.add_argument("--method", default="boknn")
    parser.add_argument("--budget", type=int, default=1000)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        run_dir = Path(tmp) / "run"
        settings = BuildSettings(
            args.robot, args.method, args.budget, args.seed, str(run_dir / "library.json")
        )
        store = start_run(settings, run_dir)
        pool = LocalExecutor(EvaluatorFactory(args.robot), args.workers)
        try:
            r = run_build(store, pool)
        finally:
            pool.close()
            store.close()
    overhead = r.optimizer_time_s + r.scheduling_time_s
    waiting = r.wall_time_s - overhead
    print(f"{args.method} on {args.robot}: {r.n_evaluated} evaluations, {args.workers} workers")
    print(f"bins filled: {len(r.library.gaits)}/{r.library.n_bins}")
    print(f"wall time: {r.wall_time_s:.1f} s ({r.n_evaluated / r.wall_time_s:.2f} eval/s)")
    print(
        f"simulation: {r.simulation_time_s:.1f} s summed over workers "
        f"({r.simulation_time_s / r.n_evaluated * 1e3:.0f} ms per evaluation); "
        f"driver waited for workers {waiting:.1f} s"
    )
    print(
        f"optimizer (ask + tell): {r.optimizer_time_s:.2f} s "
        f"({r.optimizer_time_s / r.n_evaluated * 1e3:.0f} ms per evaluation)"
    )
    print(f"scheduling (store, hand-off, progress): {r.scheduling_time_s:.2f} s")
    print(f"optimizer share: {100 * overhead / r.wall_time_s:.1f}%")


if __name__ == "__main__":
    main()
