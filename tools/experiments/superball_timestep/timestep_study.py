"""Timestep study: do the documented superball gaits score the same at dt, dt/2 and dt/4?

    python -m tools.experiments.superball_timestep.timestep_study [--seeds 8] [--out tools/experiments/superball_timestep]

For each gait in `gaitplan.robots.superball.DOCUMENTED_GAITS` and each timestep, evaluates the
gait with seeds 0..S-1 through the normal evaluator (each seed = the robust 3-start score),
and also records start 0 alone (a single run, the thesis' protocol) to show what robust scoring
buys. The rest state is re-settled at every timestep. Agreement (stated before running it):
the same majority verdict on stability, the median over seeds of the velocity within 15 % of
the model timestep's and, for a gait stable at both timesteps, of the yaw rate within 2 °/s
(an unstable gait has no yaw-rate bin, so its yaw rate scores nothing). Writes result.json, result.md
and timestep.png to --out.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from gaitplan.evaluate import Evaluator, RobotSimulator, combine_starts  # noqa: E402
from gaitplan.evaluate.sampling import read_samples  # noqa: E402
from gaitplan.robots import get_robot  # noqa: E402
from gaitplan.robots.superball import DOCUMENTED_GAITS  # noqa: E402

VELOCITY_REL_TOL = 0.15
YAW_TOL_DEG_S = 2.0


def evaluator_at(spec, dt_s: float, modify=None) -> Evaluator:
    """The normal evaluator on the robot's model with its timestep replaced (re-settled);
    `modify(model)`, if given, changes the model first."""
    model = spec.load_model()
    if modify is not None:
        modify(model)
    model.opt.timestep = dt_s
    return Evaluator(spec, simulator=RobotSimulator(spec, model=model, n_threads=2))


def evaluate_rows(evaluator: Evaluator, params: np.ndarray, seeds: list[int]):
    """Per-start measurements and the robust outcome of each row, from one set of rollouts."""
    starts = evaluator.evaluate_starts(params, seeds)
    outcomes = [
        combine_starts(evaluator.spec, st, params[i], seed)
        for i, (st, seed) in enumerate(zip(starts, seeds))
    ]
    return starts, outcomes


def evaluate_at(spec, dt_s: float, params: np.ndarray, seeds: list[int]) -> dict:
    starts, outcomes = evaluate_rows(
        evaluator_at(spec, dt_s), np.tile(params, (len(seeds), 1)), seeds
    )
    return {
        "dt_s": dt_s,
        "velocity_m_s": [o.forward_velocity_m_s for o in outcomes],
        "yaw_rate_deg_s": [o.yaw_rate_deg_s for o in outcomes],
        "stable": [o.stable for o in outcomes],
        "single_start_velocity_m_s": [s[0].velocity_m_s for s in starts],
        "single_start_yaw_rate_deg_s": [s[0].yaw_rate_deg_s for s in starts],
    }


def read_stable_samples(samples_csv: Path, *, in_bin_only: bool) -> list[dict]:
    """The stable rows of a `gaitplan sample` CSV (only those in a bin, if asked), in order."""
    rows = [r for r in read_samples(samples_csv) if r["stable"] in ("1", "True")]
    return [r for r in rows if r["bin"] != ""] if in_bin_only else rows


def rescore_at(spec, rows: list[dict], dts: list[float], modify=None) -> list[list]:
    """Each sample's outcome (its own seed, robust scoring) at every timestep in `dts`, each
    re-settled; `modify(model)` as in `evaluator_at`."""
    params = np.array([[float(r[n]) for n in spec.param_names] for r in rows])
    seeds = [int(r["seed"]) for r in rows]
    return [evaluator_at(spec, dt, modify).evaluate_batch(params, seeds) for dt in dts]


def sample_check(spec, samples_csv: Path, dts: list[float], max_samples: int) -> dict:
    """Re-score the sparsity study's stable in-bin samples at dt and dt/2 (their own seeds)."""
    rows = read_stable_samples(samples_csv, in_bin_only=True)[:max_samples]
    runs = rescore_at(spec, rows, dts[:2])
    per_sample = [
        {
            "index": int(r["index"]),
            "bin": [o.bin for o in (a, b)],
            "velocity_m_s": [o.forward_velocity_m_s for o in (a, b)],
            "yaw_rate_deg_s": [o.yaw_rate_deg_s for o in (a, b)],
        }
        for r, a, b in zip(rows, *runs)
    ]
    # the dt/2 comparison is over the samples that are in a bin at dt when re-evaluated from the
    # CSV's 7-digit parameters (a sample that drops out there is sensitive to that rounding)
    kept = [s for s in per_sample if s["bin"][0] is not None]
    v = np.array([s["velocity_m_s"] for s in kept]).reshape(-1, 2)
    y = np.array([s["yaw_rate_deg_s"] for s in kept]).reshape(-1, 2)
    b0 = [s["bin"][0] for s in kept]
    b1 = [s["bin"][1] for s in kept]
    return {
        "csv": str(samples_csv),
        "n": len(per_sample),
        "dt_s": dts[:2],
        "in_bin_at_dt": len(kept),
        "same_bin": sum(a == b for a, b in zip(b0, b1)),
        "in_a_bin_at_dt/2": sum(b is not None for b in b1),
        "within_one_bin": sum(b is not None and abs(b - a) <= 1 for a, b in zip(b0, b1)),
        "median_velocity_rel_diff": float(np.median(np.abs(v[:, 1] - v[:, 0]) / v[:, 0])),
        "velocity_within_tolerance": int(
            (np.abs(v[:, 1] - v[:, 0]) <= VELOCITY_REL_TOL * v[:, 0]).sum()
        ),
        "median_yaw_rate_diff_deg_s": float(np.median(np.abs(y[:, 1] - y[:, 0]))),
        "samples": per_sample,
    }


def compare(ref: dict, other: dict, prefix: str = "") -> dict:
    v0, v1 = (float(np.median(r[f"{prefix}velocity_m_s"])) for r in (ref, other))
    y0, y1 = (float(np.median(r[f"{prefix}yaw_rate_deg_s"])) for r in (ref, other))
    out = {
        "velocity_median_m_s": [v0, v1],
        "velocity_rel_diff": abs(v1 - v0) / max(abs(v0), 1e-9),
        "yaw_rate_median_deg_s": [y0, y1],
        "yaw_rate_diff_deg_s": abs(y1 - y0),
    }
    if not prefix:
        s0, s1 = (float(np.mean(r["stable"])) for r in (ref, other))
        out["stable_fraction"] = [s0, s1]
        both_stable = s0 > 0.5 and s1 > 0.5
        out["agrees"] = bool(
            (s0 > 0.5) == (s1 > 0.5)
            and out["velocity_rel_diff"] <= VELOCITY_REL_TOL
            and (not both_stable or out["yaw_rate_diff_deg_s"] <= YAW_TOL_DEG_S)
        )
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=8)
    parser.add_argument("--out", type=Path, default=Path("tools/experiments/superball_timestep"))
    parser.add_argument(
        "--samples",
        type=Path,
        default=None,
        help="samples.csv of a sparsity study: also re-score its stable in-bin samples at dt/2",
    )
    parser.add_argument("--max-samples", type=int, default=200)
    args = parser.parse_args()
    spec = get_robot("superball")
    base_dt = float(spec.load_model().opt.timestep)
    dts = [base_dt, base_dt / 2, base_dt / 4]
    seeds = list(range(args.seeds))
    result = {
        "robot": spec.name,
        "model_hash": spec.model_hash(),
        "seeds": seeds,
        "n_starts": spec.n_starts,
        "tolerance": {"velocity_rel": VELOCITY_REL_TOL, "yaw_rate_deg_s": YAW_TOL_DEG_S},
        "gaits": {},
    }
    for name, params in DOCUMENTED_GAITS.items():
        runs = [evaluate_at(spec, dt, np.array(params), seeds) for dt in dts]
        result["gaits"][name] = {
            "params": dict(zip(spec.param_names, params)),
            "runs": runs,
            "robust": {f"dt/{2**k}": compare(runs[0], runs[k]) for k in (1, 2)},
            "single_start": {
                f"dt/{2**k}": compare(runs[0], runs[k], "single_start_") for k in (1, 2)
            },
        }
        print(name, json.dumps(result["gaits"][name]["robust"]))
    if args.samples is not None:
        result["samples"] = sample_check(spec, args.samples, dts, args.max_samples)
        print({k: v for k, v in result["samples"].items() if k != "samples"})
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "result.json").write_text(json.dumps(result, indent=2) + "\n")
    (args.out / "result.md").write_text(markdown(result, dts))
    plot(result, dts, args.out / "timestep.png")
    print(f"wrote {args.out}")


def markdown(result: dict, dts: list[float]) -> str:
    tol = result["tolerance"]
    lines = [
        f"# Timestep study: {result['robot']} (model {result['model_hash']})",
        "",
        f"Seeds {result['seeds'][0]}..{result['seeds'][-1]}; each seed scored over "
        f"{result['n_starts']} starts (robust score) and, separately, start 0 alone. Medians over "
        f"the seeds. Agreement with dt: same majority stability verdict, velocity within "
        f"{100 * tol['velocity_rel']:.0f} %, and (if stable at both) yaw rate within "
        f"{tol['yaw_rate_deg_s']:g} deg/s.",
        "",
        "| gait | score | dt s | velocity m/s | yaw rate deg/s | stable | vs dt: dv | dyaw deg/s | agrees |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for name, g in result["gaits"].items():
        for label, prefix, table in (
            ("robust", "", g["robust"]),
            ("single", "single_start_", g["single_start"]),
        ):
            for k, run in enumerate(g["runs"]):
                v = np.median(run[f"{prefix}velocity_m_s"])
                y = np.median(run[f"{prefix}yaw_rate_deg_s"])
                st = f"{np.mean(run['stable']):.2f}" if not prefix else "–"
                if k == 0:
                    cmp = "| – | – | – |"
                else:
                    c = table[f"dt/{2**k}"]
                    agrees = ("yes" if c["agrees"] else "no") if "agrees" in c else "–"
                    cmp = f"| {100 * c['velocity_rel_diff']:.1f} % | {c['yaw_rate_diff_deg_s']:.2f} | {agrees} |"
                lines.append(
                    f"| {name} | {label} | {run['dt_s']:g} | {v:.3f} | {y:.2f} | {st} {cmp}"
                )
    if "samples" in result:
        c = result["samples"]
        n = c["n"]
        lines += [
            "",
            f"## Stable in-bin samples of the sparsity study, re-scored at dt/2 ({n} samples)",
            "",
            f"From `{c['csv']}`, each with its own seed, at dt = {c['dt_s'][0]:g} s and "
            f"{c['dt_s'][1]:g} s:",
            "",
            f"- re-evaluated at dt from the CSV's 7-digit parameters, {c['in_bin_at_dt']} of {n} "
            "are still in a bin (the rest are sensitive to that rounding alone);",
            f"- of those {c['in_bin_at_dt']}, at dt/2: same bin {c['same_bin']}, within one bin "
            f"{c['within_one_bin']}, in some bin {c['in_a_bin_at_dt/2']}; velocity within "
            f"{100 * tol['velocity_rel']:.0f} %: {c['velocity_within_tolerance']}; median velocity change "
            f"{100 * c['median_velocity_rel_diff']:.1f} %; median yaw-rate change "
            f"{c['median_yaw_rate_diff_deg_s']:.2f} deg/s",
        ]
    return "\n".join(lines) + "\n"


def plot(result: dict, dts: list[float], path: Path) -> None:
    gaits = list(result["gaits"])
    fig, axes = plt.subplots(2, len(gaits), figsize=(4.5 * len(gaits), 7))
    for j, name in enumerate(gaits):
        runs = result["gaits"][name]["runs"]
        for row, key, unit in ((0, "velocity_m_s", "m/s"), (1, "yaw_rate_deg_s", "deg/s")):
            ax = axes[row, j]
            for k, run in enumerate(runs):
                x = np.full(len(run[key]), k)
                ax.scatter(
                    x - 0.1,
                    run[key],
                    c="tab:blue",
                    s=14,
                    label="robust (3 starts)" if k == 0 else None,
                )
                ax.scatter(
                    x + 0.1,
                    run[f"single_start_{key}"],
                    c="tab:orange",
                    s=14,
                    marker="^",
                    label="single start" if k == 0 else None,
                )
            ax.set_xticks(range(len(runs)), [f"{r['dt_s']:g}" for r in runs])
            ax.set_xlabel("timestep (s)")
            ax.set_ylabel(f"{key.rsplit('_', 2)[0].replace('_', ' ')} ({unit})")
            if row == 0:
                ax.set_title(
                    f"{name}: {', '.join(f'{v:g}' for v in result['gaits'][name]['params'].values())}",
                    fontsize=9,
                )
            if row == 0 and j == 0:
                ax.legend(fontsize=8)
    fig.suptitle(
        f"{result['robot']}: documented gaits at dt, dt/2, dt/4 (one point per seed)", fontsize=10
    )
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
