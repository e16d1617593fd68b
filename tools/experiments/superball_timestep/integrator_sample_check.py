"""Side check for the timestep study: re-score a sparsity study's robustly stable samples at two
timesteps with one integrator, and say how many keep their verdict and their bin.

    python -m tools.experiments.superball_timestep.integrator_sample_check SAMPLES_CSV INTEGRATOR DT,DT [--out result.json]

INTEGRATOR is euler, implicitfast or rk4 (set by `timestep_variants.apply`). Every stable row of the CSV (in
a bin or not) is scored with its own seed at both timesteps, each re-settled.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from gaitplan.robots import get_robot
from tools.experiments.superball_timestep.timestep_study import read_stable_samples, rescore_at
from tools.experiments.superball_timestep.timestep_variants import apply


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("samples", type=Path)
    parser.add_argument("integrator", choices=["euler", "implicitfast", "rk4"])
    parser.add_argument("dts", help="two timesteps in s, comma-separated")
    parser.add_argument("--out", type=Path, default=None)
    args = parser.parse_args()
    dts = [float(x) for x in args.dts.split(",")]
    if len(dts) != 2:
        raise SystemExit(f"dts: expected two timesteps, got {args.dts!r}")
    spec = get_robot("superball")
    rows = read_stable_samples(args.samples, in_bin_only=False)
    a, b = rescore_at(spec, rows, dts, lambda model: apply(args.integrator, model))
    stable = [(x, y) for x, y in zip(a, b) if x.stable]
    in_bin = [(x, y) for x, y in stable if x.bin is not None]
    dyaw = np.array([abs(x.yaw_rate_deg_s - y.yaw_rate_deg_s) for x, y in stable])
    dv = np.array(
        [
            abs(y.forward_velocity_m_s - x.forward_velocity_m_s) / x.forward_velocity_m_s
            for x, y in stable
        ]
    )
    summary = {
        "samples": str(args.samples),
        "integrator": args.integrator,
        "dt_s": dts,
        "stable_rows_in_csv": len(rows),
        "stable_at_dt": len(stable),
        "of_those_stable_at_dt2": sum(y.stable for _, y in stable),
        "yaw_rate_change_deg_s_median_p90": [
            float(np.median(dyaw)),
            float(np.percentile(dyaw, 90)),
        ],
        "velocity_rel_change_median_p90": [float(np.median(dv)), float(np.percentile(dv, 90))],
        "in_bin_at_dt": len(in_bin),
        "of_those_same_bin_at_dt2": sum(x.bin == y.bin for x, y in in_bin),
        "of_those_within_one_bin": sum(
            y.bin is not None and abs(x.bin - y.bin) <= 1 for x, y in in_bin
        ),
    }
    print(json.dumps(summary))
    if args.out is not None:
        args.out.write_text(json.dumps(summary, indent=2) + "\n")


if __name__ == "__main__":
    main()
