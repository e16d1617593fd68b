"""Mirror test of superball (issue 24): is its left turn the robot or a bug?

    python tools/experiments/superball_mirror/mirror_study.py [--n 50] [--seed 0] [--out DIR]

Gaits: the four documented ones (evaluation seed 0) and the first `--n` gaits of the sparsity
study's uniform plan (`gaitplan.evaluate.sampling.sample_plan`, seed `--seed`: the same
parameters as the first rows of `gaitplan sample --seed 0`, each with its plan seed); or, with
`--stable-from samples.csv`, the first `--n` robustly stable samples of a sparsity study (the
population of which 95.5 % turn left), with their seeds. Each gait is scored by the robot's own evaluator (3 starts, medians) in six set-ups:

- original: the gait on superball.xml.
- mirror: the same gait on the generator's mirror model (`mjcf(mirror=True)`, reflected through
  the vertical xz plane, each cable named as the cable it is the image of), so the actuator
  map is the identity by name. Physics and measurement are right only if its yaw is -original.
- swapped: A_L <-> A_R on the original (the issue's "triangles swapped").
- swapped-reversed: A_L <-> A_R and dphi -> -dphi on the original.
- inverted-signals: the gait's own setpoints, each moved to the cable the structure's inversion
  maps it to (ring k -> ring k+3, left k <-> right k; symmetry.py derives this map), on the
  original as it rests. The mirror model is exactly the original turned upside down with that
  relabelling (reflection = inversion x half-turn), so this is the mirror image of the gait's
  *signals*; its yaw is -original only if the robot resting on its face were mirror-symmetric.
- flipped: the same relabelled signals on the original turned over (half-turn about the y
  axis) so that it rests on its opposite face, as the mirror model does: expected -original
  up to the gait's sensitivity to its start (the two start about 1e-6 m apart, the MJCF's
  6-decimal rounding).
- perturbed: the gait on the original with rod0 placed 1 um off before the rest settle: how
  far a 1e-6 m difference in the start moves each gait's measured yaw (chaotic flopping).

Writes results.csv (one row per gait and set-up) and summary.json (the deciding numbers).
"""

from __future__ import annotations

import argparse
import csv
import json
from dataclasses import replace
from pathlib import Path

import mujoco
import numpy as np

from gaitplan.evaluate import Evaluator, RobotSimulator
from gaitplan.evaluate.sampling import read_samples, sample_plan
from gaitplan.robots import RobotSpec, get_robot
from gaitplan.robots.superball import DOCUMENTED_GAITS
from gaitplan.robots.superball_mjcf import mjcf, world_nodes

SETUPS = (
    "original",
    "mirror",
    "swapped",
    "swapped-reversed",
    "inverted-signals",
    "flipped",
    "perturbed",
)
# yaw expected as a multiple of the original's if the set-up were an exact mirror (-1) or copy
EXPECTED_SIGN = {"perturbed": 1.0}
PERTURBATION_M = 1e-6  # "perturbed": rod0 starts this far off along x, the size of the MJCF's
# 6-decimal rounding by which "flipped" and "mirror" start apart
# the inversion of the actuated structure (symmetry.json: the element of kind "inversion")
INVERSION = {
    **{f"ring{k}": f"ring{(k + 3) % 6}" for k in range(6)},
    **{f"left{k}": f"right{k}" for k in range(3)},
    **{f"right{k}": f"left{k}" for k in range(3)},
}
CHUNK = 8  # gaits per rollout batch
HALF_TURN_Y = np.array([0.0, 0.0, 1.0, 0.0])  # quaternion of a half-turn about the y axis


def flipped_model(spec: RobotSpec) -> mujoco.MjModel:
    """superball.xml with its rods' initial poses turned a half-turn about the vertical line
    through the body's centre's y axis: the robot starts on its opposite (top) face."""
    model = spec.load_model()
    nodes, _ = world_nodes()
    centre = nodes.mean(axis=0)
    for k in range(6):
        adr = int(model.jnt_qposadr[model.joint(f"rod{k}").id])
        pos = model.qpos0[adr : adr + 3]
        model.qpos0[adr : adr + 3] = (2 * centre[0] - pos[0], pos[1], 2 * centre[2] - pos[2])
        quat = np.empty(4)
        mujoco.mju_mulQuat(quat, HALF_TURN_Y, model.qpos0[adr + 3 : adr + 7].copy())
        model.qpos0[adr + 3 : adr + 7] = quat
    return model


def perturbed_model(spec: RobotSpec) -> mujoco.MjModel:
    """superball.xml with rod0 starting `PERTURBATION_M` further along x."""
    model = spec.load_model()
    model.qpos0[int(model.jnt_qposadr[model.joint("rod0").id])] += PERTURBATION_M
    return model


def evaluators(spec: RobotSpec) -> dict[str, Evaluator]:
    """One evaluator per model/actuator wiring the six set-ups need."""
    inverted = replace(spec, actuators=tuple(INVERSION[a] for a in spec.actuators))
    mirror = mujoco.MjModel.from_xml_string(mjcf(mirror=True))
    return {
        "original": Evaluator(spec),
        "mirror": Evaluator(spec, simulator=RobotSimulator(spec, model=mirror)),
        "inverted-signals": Evaluator(inverted),
        "flipped": Evaluator(inverted, simulator=RobotSimulator(inverted, flipped_model(spec))),
        "perturbed": Evaluator(spec, simulator=RobotSimulator(spec, perturbed_model(spec))),
    }


def setup_params(params: np.ndarray, setup: str) -> np.ndarray:
    """The CPG parameters ``(n, 5)`` a set-up runs: (nu, dphi, A_L, A_C, A_R) rows."""
    p = params.copy()
    if setup in ("swapped", "swapped-reversed"):
        p[:, [2, 4]] = params[:, [4, 2]]
    if setup == "swapped-reversed":
        p[:, 1] = -params[:, 1]
    return p


def gait_set(spec: RobotSpec, n: int, seed: int, stable_from: Path | None):
    """Names, params ``(m, 5)`` and seeds: documented + uniform plan, or the first `n` robustly
    stable samples of a sparsity study's samples.csv (with the seeds they were scored with)."""
    if stable_from is not None:
        rows = [r for r in read_samples(stable_from) if r["stable"] == "1"][:n]
        names = [f"sample{r['index']}" for r in rows]
        params = np.array([[float(r[k]) for k in spec.param_names] for r in rows])
        return names, params, [int(r["seed"]) for r in rows]
    names = list(DOCUMENTED_GAITS)
    params = np.array([DOCUMENTED_GAITS[g] for g in names], dtype=float)
    sampled, sample_seeds = sample_plan(spec, n, seed)
    names += [f"sample{i}" for i in range(n)]
    seeds = [0] * len(DOCUMENTED_GAITS) + [int(s) for s in sample_seeds]
    return names, np.concatenate([params, sampled]), seeds


def run(n: int, seed: int, stable_from: Path | None = None) -> list[dict]:
    spec = get_robot("superball")
    names, params, seeds = gait_set(spec, n, seed, stable_from)
    evals = evaluators(spec)
    rows = []
    for setup in SETUPS:
        evaluator = evals.get(setup, evals["original"])
        p_setup = setup_params(params, setup)
        outcomes = []
        for i in range(0, len(params), CHUNK):  # bounded memory: the rollout holds every step
            outcomes += evaluator.evaluate_batch(p_setup[i : i + CHUNK], seeds[i : i + CHUNK])
        for name, p, s, o in zip(names, params, seeds, outcomes):
            rows.append(
                {
                    "gait": name,
                    "seed": s,
                    **dict(zip(spec.param_names, (float(v) for v in p))),
                    "setup": setup,
                    "forward_velocity_m_s": o.forward_velocity_m_s,
                    "yaw_rate_deg_s": o.yaw_rate_deg_s,
                    "stable": int(o.stable),
                    "diverged": int(o.diverged),
                }
            )
        print(f"{setup}: {len(outcomes)} gaits")
    return rows


def summarise(rows: list[dict]) -> dict:
    """Per set-up: how far its yaw is from -original (from +original for "perturbed")."""
    yaw = {(r["gait"], r["setup"]): r["yaw_rate_deg_s"] for r in rows}
    ok = {r["gait"] for r in rows if not r["diverged"]}
    ok -= {r["gait"] for r in rows if r["diverged"]}
    gaits = sorted(ok, key=lambda g: [r["gait"] for r in rows].index(g))
    documented = [g for g in gaits if not g.startswith("sample")]
    samples = [g for g in gaits if g.startswith("sample")]
    original = np.array([yaw[(g, "original")] for g in samples])
    out = {
        "n_documented": len(documented),
        "n_samples_not_diverged": len(samples),
        "documented": {g: {s: round(yaw[(g, s)], 3) for s in SETUPS} for g in documented},
        "samples_left_turning_fraction": {
            s: round(float(np.mean([yaw[(g, s)] > 0 for g in samples])), 3) for s in SETUPS
        },
        "samples_mean_yaw_deg_s": {
            s: round(float(np.mean([yaw[(g, s)] for g in samples])), 3) for s in SETUPS
        },
        "samples_original_abs_yaw_median_deg_s": round(float(np.median(np.abs(original))), 3),
    }
    for s in SETUPS[1:]:
        sign = EXPECTED_SIGN.get(s, -1.0)
        residual = np.array([yaw[(g, s)] - sign * yaw[(g, "original")] for g in gaits])
        key = f"{s}_minus_original" if sign > 0 else f"{s}_plus_original"
        out[key] = {
            "max_abs_deg_s": round(float(np.abs(residual).max()), 6),
            "median_abs_deg_s": round(float(np.median(np.abs(residual))), 6),
            "within_0.01_deg_s": int((np.abs(residual) <= 0.01).sum()),
            "within_1_deg_s": int((np.abs(residual) <= 1.0).sum()),
            "expected_sign_fraction": round(
                float(np.mean([yaw[(g, s)] * yaw[(g, "original")] * sign > 0 for g in gaits])), 3
            ),
        }
    return out


def read_rows(path: Path) -> list[dict]:
    """results.csv back as the rows `summarise` reads."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        r["yaw_rate_deg_s"] = float(r["yaw_rate_deg_s"])
        r["diverged"] = int(r["diverged"])
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=50, help="sampled gaits")
    parser.add_argument("--seed", type=int, default=0, help="seed of the uniform plan")
    parser.add_argument("--out", type=Path, default=Path(__file__).parent)
    parser.add_argument(
        "--stable-from",
        type=Path,
        help="instead: the first N robustly stable samples of this sparsity samples.csv",
    )
    parser.add_argument(
        "--summary-only", action="store_true", help="re-summarise OUT/results.csv, no simulation"
    )
    args = parser.parse_args()
    if args.summary_only:
        rows = read_rows(args.out / "results.csv")
    else:
        rows = run(args.n, args.seed, args.stable_from)
        args.out.mkdir(parents=True, exist_ok=True)
        with open(args.out / "results.csv", "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)
    summary = summarise(rows)
    (args.out / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
    print(json.dumps(summary, indent=1))


if __name__ == "__main__":
    main()
