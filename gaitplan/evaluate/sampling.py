"""Uniform random sampling of a robot's CPG box (thesis §4.3, Fig. 4.1): how sparse are gaits?

`run_sampling` evaluates N uniform random parameter vectors in worker processes and appends
each finished chunk to `samples.csv` in the output folder, so an interrupted run resumes where
it stopped (`run.json` pins the robot model, N and seed it belongs to). `summarise` and
`plot_scatter` turn the CSV into the study's summary and its Fig. 4.1-style scatter.
"""

from __future__ import annotations

import csv
import json
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

import numpy as np

from gaitplan.errors import InputError
from gaitplan.evaluate.evaluator import Evaluator, combine_starts
from gaitplan.robots import RobotSpec, get_robot

OUTCOME_COLUMNS = (
    "forward_velocity_m_s",
    "yaw_rate_deg_s",
    "yaw_rate_spread_deg_s",
    "stable",
    "bin",
    "diverged",
    "tipped",
    "start_velocity_min_m_s",
    "start_velocity_max_m_s",
    "start_yaw_rate_min_deg_s",
    "start_yaw_rate_max_deg_s",
)

_worker_evaluator: Evaluator | None = None


def sample_plan(spec: RobotSpec, n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """The study's inputs: params ``(n, n_params)`` uniform in the box, one eval seed each."""
    if n < 1:
        raise InputError(f"-n: need at least 1 sample, got {n}")
    rng = np.random.default_rng(seed)
    params = rng.uniform(spec.lower_bounds, spec.upper_bounds, (n, spec.n_params))
    return params, rng.integers(0, 2**31 - 1, n)


def _init_worker(robot: str) -> None:
    global _worker_evaluator
    _worker_evaluator = Evaluator(get_robot(robot))


def _evaluate_chunk(indices: np.ndarray, params: np.ndarray, seeds: np.ndarray) -> list[list]:
    evaluator = _worker_evaluator
    starts = evaluator.evaluate_starts(params, seeds)
    rows = []
    for i, p, s, st in zip(indices, params, seeds, starts):
        o = combine_starts(evaluator.spec, st, p, int(s))
        v = [m.velocity_m_s for m in st]
        y = [m.yaw_rate_deg_s for m in st]
        rows.append(
            [int(i), int(s), *(repr(float(x)) for x in p)]
            + [repr(o.forward_velocity_m_s), repr(o.yaw_rate_deg_s)]
            + [repr(o.yaw_rate_spread_deg_s), int(o.stable), "" if o.bin is None else o.bin]
            + [int(o.diverged), int(o.tipped)]
            + [repr(min(v)), repr(max(v)), repr(min(y)), repr(max(y))]
        )
    return rows


def _check_run_file(out: Path, run: dict) -> None:
    path = out / "run.json"
    if path.exists():
        previous = json.loads(path.read_text())
        if previous != run:
            raise InputError(
                f"{path}: this folder holds a different study ({previous}); "
                "use another --out or delete it"
            )
    else:
        path.write_text(json.dumps(run, indent=2) + "\n")


def read_samples(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def run_sampling(
    spec: RobotSpec,
    n: int,
    seed: int,
    out: Path,
    workers: int = 2,
    chunk: int = 16,
    progress: Callable[[int, int], None] | None = None,
) -> Path:
    """Evaluate the N samples not yet in `out/samples.csv`; returns the CSV's path.

    `progress(done, total)` is called after every finished chunk.
    """
    out.mkdir(parents=True, exist_ok=True)
    params, seeds = sample_plan(spec, n, seed)
    run = {"robot": spec.name, "model_hash": spec.model_hash(), "n": n, "seed": seed}
    _check_run_file(out, run)
    csv_path = out / "samples.csv"
    header = ["index", "seed", *spec.param_names, *OUTCOME_COLUMNS]
    done: set[int] = set()
    if csv_path.exists():
        done = {int(r["index"]) for r in read_samples(csv_path)}
    else:
        with open(csv_path, "w", newline="") as f:
            csv.writer(f).writerow(header)
    todo = np.array([i for i in range(n) if i not in done], dtype=int)
    if progress:
        progress(len(done), n)
    chunks = [todo[k : k + chunk] for k in range(0, len(todo), chunk)]
    with (
        ProcessPoolExecutor(workers, initializer=_init_worker, initargs=(spec.name,)) as pool,
        open(csv_path, "a", newline="") as f,
    ):
        writer = csv.writer(f)
        futures = [pool.submit(_evaluate_chunk, c, params[c], seeds[c]) for c in chunks]
        for future in as_completed(futures):
            rows = future.result()
            writer.writerows(rows)
            f.flush()
            done.update(r[0] for r in rows)
            if progress:
                progress(len(done), n)
    return csv_path


def summarise(spec: RobotSpec, rows: list[dict]) -> dict:
    """Unstable fraction, count/fraction and velocity spread per bin, across-start spread."""
    n = len(rows)
    stable = np.array([r["stable"] == "1" for r in rows])
    bins = np.array([int(r["bin"]) if r["bin"] != "" else -1 for r in rows])
    velocity = np.array([float(r["forward_velocity_m_s"]) for r in rows])
    v_range = np.array(
        [float(r["start_velocity_max_m_s"]) - float(r["start_velocity_min_m_s"]) for r in rows]
    )
    y_range = np.array(
        [float(r["start_yaw_rate_max_deg_s"]) - float(r["start_yaw_rate_min_deg_s"]) for r in rows]
    )
    edges = spec.yaw_rate_bin_edges_deg_s
    per_bin = []
    for k in range(spec.n_bins):
        v = velocity[bins == k]
        per_bin.append(
            {
                "bin": k,
                "yaw_rate_range_deg_s": [edges[k], edges[k + 1]],
                "count": int(len(v)),
                "fraction": len(v) / n,
                "velocity_min_m_s": float(v.min()) if len(v) else None,
                "velocity_median_m_s": float(np.median(v)) if len(v) else None,
                "velocity_max_m_s": float(v.max()) if len(v) else None,
            }
        )
    return {
        "robot": spec.name,
        "model_hash": spec.model_hash(),
        "n_samples": n,
        "n_starts_per_sample": int(spec.extra.get("n_starts", 1)),
        "unstable_count": int((~stable).sum()),
        "unstable_fraction": float((~stable).mean()),
        "stable_outside_bins_count": int((stable & (bins < 0)).sum()),
        "diverged_count": int(sum(r["diverged"] == "1" for r in rows)),
        "per_bin": per_bin,
        "median_velocity_all_m_s": float(np.median(velocity)),
        "median_start_velocity_range_m_s": float(np.median(v_range)),
        "median_start_yaw_rate_range_deg_s": float(np.median(y_range)),
        "median_start_yaw_rate_range_stable_deg_s": (
            float(np.median(y_range[stable])) if stable.any() else None
        ),
    }


def summary_markdown(summary: dict) -> str:
    lines = [
        f"# Sparsity study: {summary['robot']} (model {summary['model_hash']})",
        "",
        f"- samples: {summary['n_samples']}, each scored over "
        f"{summary['n_starts_per_sample']} starts",
        f"- unstable: {summary['unstable_count']} "
        f"({100 * summary['unstable_fraction']:.1f} %); diverged: {summary['diverged_count']}",
        f"- stable but outside all bins: {summary['stable_outside_bins_count']}",
        f"- median across-start range: velocity {summary['median_start_velocity_range_m_s']:.3f}"
        f" m/s, yaw rate {summary['median_start_yaw_rate_range_deg_s']:.2f} deg/s (all samples)",
        "",
        "| bin | yaw rate deg/s | count | % of samples | velocity min / median / max m/s |",
        "|---|---|---|---|---|",
    ]
    for b in summary["per_bin"]:
        lo, hi = b["yaw_rate_range_deg_s"]
        v = (
            f"{b['velocity_min_m_s']:.3f} / {b['velocity_median_m_s']:.3f} / "
            f"{b['velocity_max_m_s']:.3f}"
            if b["count"]
            else "–"
        )
        lines.append(
            f"| {b['bin']} | [{lo:g}, {hi:g}) | {b['count']} | {100 * b['fraction']:.2f} | {v} |"
        )
    return "\n".join(lines) + "\n"


def plot_scatter(spec: RobotSpec, rows: list[dict], summary: dict, path: Path) -> None:
    """Fig. 4.1 (right): forward velocity against yaw rate, bins shaded, unstable share marked."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    edges = spec.yaw_rate_bin_edges_deg_s
    stable = np.array([r["stable"] == "1" for r in rows])
    yaw = np.array([float(r["yaw_rate_deg_s"]) for r in rows])
    velocity = np.array([float(r["forward_velocity_m_s"]) for r in rows])
    bins = np.array([int(r["bin"]) if r["bin"] != "" else -1 for r in rows])
    margin = 0.25 * (edges[-1] - edges[0])
    lo, hi = edges[0] - margin, edges[-1] + margin
    fig, ax = plt.subplots(figsize=(11, 6))
    for k in range(spec.n_bins):
        ax.axvspan(edges[k], edges[k + 1], color="0.85" if k % 2 == 0 else "0.93", zorder=0)
    shown = ~stable & (yaw >= lo) & (yaw <= hi)
    ax.scatter(yaw[shown], velocity[shown], s=3, c="tab:red", alpha=0.25, lw=0, zorder=1)
    in_bin = bins >= 0
    ax.scatter(yaw[in_bin], velocity[in_bin], s=8, c=bins[in_bin], cmap="viridis", zorder=2)
    outside = stable & ~in_bin
    ax.scatter(yaw[outside], velocity[outside], s=8, c="0.3", marker="x", lw=0.6, zorder=2)
    top = max(float(velocity.max()), 0.1) * 1.12
    for b in summary["per_bin"]:
        k = b["bin"]
        ax.text(
            0.5 * (edges[k] + edges[k + 1]),
            top * 0.985,
            f"{k}\n{b['count']}\n{100 * b['fraction']:.1f}%",
            ha="center",
            va="top",
            fontsize=7,
        )
    ax.axhline(spec.stability.min_forward_velocity_m_s, color="k", lw=0.7, ls="--")
    ax.set_xlim(lo, hi)
    ax.set_ylim(min(float(velocity.min()), 0.0) - 0.02, top)
    ax.set_xlabel("yaw rate of the direction of travel (deg/s)")
    ax.set_ylabel("forward velocity of the CoM (m/s)")
    n_out = int((~stable & ~shown).sum())
    ax.set_title(
        f"{spec.name}: {summary['n_samples']} uniform samples; red = unstable "
        f"{100 * summary['unstable_fraction']:.1f} % ({summary['unstable_count']}, "
        f"{n_out} of them off the axis); coloured = stable, by bin (count, %); "
        f"x = stable outside the bins; dashed = speed threshold",
        fontsize=8,
    )
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def write_report(spec: RobotSpec, out: Path) -> dict:
    """summary.json, summary.md and scatter.png from `out/samples.csv`; returns the summary."""
    rows = read_samples(out / "samples.csv")
    if not rows:
        raise InputError(f"{out / 'samples.csv'}: no samples yet")
    summary = summarise(spec, rows)
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    (out / "summary.md").write_text(summary_markdown(summary))
    plot_scatter(spec, rows, summary, out / "scatter.png")
    return summary


__all__ = [
    "OUTCOME_COLUMNS",
    "read_samples",
    "run_sampling",
    "sample_plan",
    "summarise",
    "summary_markdown",
    "write_report",
]
