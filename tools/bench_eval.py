"""Evaluator speed against the physical limit: raw `mujoco.rollout` with precomputed controls.

    python tools/bench_eval.py [--robot snake7] [--batch 32] [--repeats 3]

Times, for the same model, horizon and batch: the full evaluator (CPG + physics + measurement)
and a bare `mujoco.rollout` of controls computed beforehand, each with 1 and 2 threads. A robot
scored over several starts (`RobotSpec.n_starts`) is one rollout per start in both. Prints
ratios; the last line is `eval/limit ratio: X.XX` at 1 worker (1.00 = no overhead at all).
"""

from __future__ import annotations

import argparse
import time

import mujoco
import mujoco.rollout
import numpy as np

from gaitplan.evaluate import Evaluator, RobotSimulator
from gaitplan.robots import BUILT_IN, get_robot


def best_time(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def bench(robot: str, batch: int, repeats: int) -> float:
    spec = get_robot(robot)
    rng = np.random.default_rng(0)
    params = rng.uniform(spec.lower_bounds, spec.upper_bounds, (batch, spec.n_params))
    seeds = list(range(batch))
    results = {}
    for threads in (1, 2):
        sim = RobotSimulator(spec, n_threads=threads)
        evaluator = Evaluator(spec, simulator=sim)
        n = evaluator.horizon_steps
        # the same physics the evaluator does: n_starts rollouts per gait (1 for snake7)
        k = evaluator.n_starts
        cpg_states = np.stack(
            [sim.cpg.initial_state(np.random.default_rng(s)) for s in seeds for _ in range(k)]
        )
        setpoints, _ = sim.cpg.run(cpg_states, np.repeat(params, k, axis=0), n, sim.dt_s)
        control = np.zeros((batch * k, n, sim.model.nu))
        control[:, :, [sim.model.actuator(a).id for a in spec.actuators]] = setpoints
        initial = np.tile(sim.rest_state, (batch * k, 1))
        datas = [mujoco.MjData(sim.model) for _ in range(threads)]
        evaluator.evaluate_batch(params[:2], seeds[:2])  # warm-up

        def limit(sim=sim, datas=datas, initial=initial, control=control):
            mujoco.rollout.rollout(sim.model, datas, initial, control)

        def full(evaluator=evaluator):
            evaluator.evaluate_batch(params, seeds)

        results[threads] = (best_time(limit, repeats), best_time(full, repeats))
        t_limit, t_eval = results[threads]
        print(
            f"{robot} {threads} worker(s): batch {batch} x {k} start(s) x {n * sim.dt_s:g} s | "
            f"limit {t_limit:.2f} s ({t_limit / batch * 1e3:.0f} ms/gait) | "
            f"evaluator {t_eval:.2f} s ({t_eval / batch * 1e3:.0f} ms/gait) | "
            f"eval/limit {t_limit / t_eval:.2f}"
        )
    speedup = results[1][1] / results[2][1]
    print(f"{robot} evaluator speed-up 2 workers / 1 worker: {speedup:.2f}x")
    return results[1][0] / results[1][1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robot", action="append", choices=sorted(BUILT_IN))
    parser.add_argument("--batch", type=int, default=32)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    robots = args.robot or sorted(BUILT_IN)
    ratios = {r: bench(r, args.batch, args.repeats) for r in robots}
    for robot, ratio in ratios.items():
        print(f"{robot} eval/limit ratio: {ratio:.2f}")
    print(f"eval/limit ratio: {min(ratios.values()):.2f}")


if __name__ == "__main__":
    main()
