"""Uniform random sampling of a robot's CPG box (thesis §4.3, Fig. 4.1): how sparse are gaits?

`run_sampling` evaluates N uniform random parameter vectors on a `gaitplan.workers` pool and appends
each finished chunk to `samples.csv` in the output folder, so an interrupted run resumes where
it stopped (`run.json` pins the robot model, N and seed it belongs to). `summarise` and
`plot_scatter` turn the CSV into the study's summary and its Fig. 4.1-style scatter.
"""

from __future__ import annotations

import csv
import io
import json
from collections.abc import Callable
from pathlib import Path

import numpy as np

from gaitplan.errors import InputError
from gaitplan.evaluate.evaluator import Evaluator, EvaluatorFactory, combine_starts, start_is_stable
from gaitplan.files import load_json, open_append, read_text, write_atomic, write_via
from gaitplan.robots import RobotSpec
from gaitplan.workers import make_pool
from gaitplan.worlds import EARTH, World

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
    "stable_starts",
    "start0_velocity_m_s",
    "start0_yaw_rate_deg_s",
    "start0_stable",
)


def check_n_samples(n: int) -> None:
    if n < 1:
        raise InputError(f"n: need at least 1 sample, got {n}", parameter="n")


def sample_plan(spec: RobotSpec, n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """The study's inputs: params ``(n, n_params)`` uniform in the box, one eval seed each."""
    check_n_samples(n)
    rng = np.random.default_rng(seed)
    params = rng.uniform(spec.lower_bounds, spec.upper_bounds, (n, spec.n_params))
    return params, rng.integers(0, 2**31 - 1, n)


def _evaluate_chunk(
    evaluator: Evaluator, indices: np.ndarray, params: np.ndarray, seeds: np.ndarray
) -> list[list]:
    spec = evaluator.spec
    starts = evaluator.evaluate_starts(params, seeds)
    rows = []
    for i, p, s, st in zip(indices, params, seeds, starts):
        o = combine_starts(spec, st, p, int(s))
        v = [m.velocity_m_s for m in st]
        y = [m.yaw_rate_deg_s for m in st]
        alone = [start_is_stable(spec, m) for m in st]
        rows.append(
            [int(i), int(s), *(_num(x) for x in p)]
            + [_num(o.forward_velocity_m_s), _num(o.yaw_rate_deg_s)]
            + [_num(o.yaw_rate_spread_deg_s), int(o.stable), "" if o.bin is None else o.bin]
            + [int(o.diverged), int(o.tipped)]
            + [_num(min(v)), _num(max(v)), _num(min(y)), _num(max(y))]
            + [sum(alone), _num(v[0]), _num(y[0]), int(alone[0])]
        )
    return rows


def _num(x: float) -> str:
    """7 significant digits: far below the measurement's own spread, keeps the CSV small."""
    return f"{float(x):.7g}"


def _check_run_file(out: Path, run: dict) -> None:
    path = out / "run.json"
    if path.exists() or path.is_symlink():
        previous = load_json(path)
        if previous != run:
            raise InputError(
                f"{path}: this folder holds a different study ({previous}); "
                "use another out folder or delete it",
                parameter="out",
            )
    else:
        write_atomic(path, json.dumps(run, indent=2) + "\n")


def _open_study(spec: RobotSpec, n: int, seed: int, out: Path, world: World = EARTH) -> Path:
    """`out/samples.csv` of this study (created with its header); InputError for another study."""
    out.mkdir(parents=True, exist_ok=True)
    run = {"robot": spec.name, "model_hash": spec.model_hash(), "n": n, "seed": seed}
    if not world.is_default:  # an Earth study's run.json stays as it was
        run["world"] = world.record()
    _check_run_file(out, run)
    csv_path = out / "samples.csv"
    if not (csv_path.exists() or csv_path.is_symlink()):
        header = io.StringIO()
        csv.writer(header).writerow(["index", "seed", *spec.param_names, *OUTCOME_COLUMNS])
        write_atomic(csv_path, header.getvalue())
    return csv_path


def read_samples(path: Path) -> list[dict]:
    """The rows of a study's samples.csv (a regular file; a FIFO or a link loop is refused)."""
    text = read_text(path, is_input=False)  # the study's own output, appended to
    return list(csv.DictReader(io.StringIO(text, newline="")))


def _indices(rows: list[dict], path: Path) -> set[int]:
    """The sample indices in `rows` of `path`, or InputError for a damaged CSV."""
    try:
        return {int(r["index"]) for r in rows}
    except (KeyError, TypeError, ValueError):
        raise InputError(
            f"{path}: not a samples CSV of gaitplan (an index column of integers); "
            "use another out folder or delete it",
            parameter="out",
        ) from None


def run_sampling(
    spec: RobotSpec,
    n: int,
    seed: int,
    out: Path,
    workers: int = 2,
    chunk: int = 16,
    progress: Callable[[int, int], None] | None = None,
    executor: str = "local",
    address: str | None = None,
    world: World = EARTH,
) -> Path:
    """Evaluate the N samples not yet in `out/samples.csv` (simulated in `world`); returns the
    CSV's path.

    `progress(done, total)` is called after every finished chunk. The chunks run on `workers`
    workers of the `executor` (``local`` or ``ray`` at `address`, see `gaitplan.workers`); each
    sample's evaluation seed is fixed by the study's seed, so every executor writes the same rows.
    """
    params, seeds = sample_plan(spec, n, seed)
    setup = EvaluatorFactory(spec.reference, world)
    with make_pool(executor, workers, setup, address) as pool:  # before any write
        csv_path = _open_study(spec, n, seed, out, world)
        done = _indices(read_samples(csv_path), csv_path)
        todo = np.array([i for i in range(n) if i not in done], dtype=int)
        if progress:
            progress(len(done), n)
        for k in range(0, len(todo), chunk):
            c = todo[k : k + chunk]
            pool.submit(_evaluate_chunk, c, params[c], seeds[c])
        with open_append(csv_path) as f:
            writer = csv.writer(f)
            while pool.n_pending:
                for result in pool.wait_any():
                    rows = result.value()  # a failed chunk stops the study; finished ones stay
                    writer.writerows(rows)
                    f.flush()
                    done.update(r[0] for r in rows)
                    if progress:
                        progress(len(done), n)
    return csv_path


def _columns(rows: list[dict], spec: RobotSpec, single_start: bool) -> dict[str, np.ndarray]:
    """stable, bin, yaw, velocity arrays: robust (all starts) or start 0 alone."""
    if single_start:
        yaw = np.array([float(r["start0_yaw_rate_deg_s"]) for r in rows])
        velocity = np.array([float(r["start0_velocity_m_s"]) for r in rows])
        stable = np.array([r["start0_stable"] == "1" for r in rows])
        bins = np.array(
            [spec.bin_of(y, v) if st else None for y, v, st in zip(yaw, velocity, stable)]
        )
        bins = np.array([-1 if b is None else b for b in bins])
    else:
        yaw = np.array([float(r["yaw_rate_deg_s"]) for r in rows])
        velocity = np.array([float(r["forward_velocity_m_s"]) for r in rows])
        stable = np.array([r["stable"] == "1" for r in rows])
        bins = np.array([int(r["bin"]) if r["bin"] != "" else -1 for r in rows])
    return {"stable": stable, "bin": bins, "yaw": yaw, "velocity": velocity}


def _bin_table(spec: RobotSpec, c: dict[str, np.ndarray]) -> dict:
    n = len(c["stable"])
    per_bin = []
    for k in range(spec.n_bins):
        v = c["velocity"][c["bin"] == k]
        yaw_range, speed_range = spec.bin_ranges(k)
        per_bin.append(
            {
                "bin": k,
                "yaw_rate_range_deg_s": list(yaw_range),
                **({} if speed_range is None else {"speed_range_m_s": list(speed_range)}),
                "count": int(len(v)),
                "fraction": len(v) / n,
                "velocity_min_m_s": float(v.min()) if len(v) else None,
                "velocity_median_m_s": float(np.median(v)) if len(v) else None,
                "velocity_max_m_s": float(v.max()) if len(v) else None,
            }
        )
    return {
        "unstable_count": int((~c["stable"]).sum()),
        "unstable_fraction": float((~c["stable"]).mean()),
        "stable_outside_bins_count": int((c["stable"] & (c["bin"] < 0)).sum()),
        "per_bin": per_bin,
    }


def summarise(spec: RobotSpec, rows: list[dict]) -> dict:
    """Unstable fraction and count/velocity spread per bin, robust and single-start."""
    robust = _columns(rows, spec, single_start=False)
    v_range = np.array(
        [float(r["start_velocity_max_m_s"]) - float(r["start_velocity_min_m_s"]) for r in rows]
    )
    y_range = np.array(
        [float(r["start_yaw_rate_max_deg_s"]) - float(r["start_yaw_rate_min_deg_s"]) for r in rows]
    )
    n_stable_starts = np.array([int(r["stable_starts"]) for r in rows])
    k = spec.n_starts
    return {
        "robot": spec.name,
        "model_hash": spec.model_hash(),
        "n_samples": len(rows),
        "n_starts_per_sample": k,
        **_bin_table(spec, robust),
        "diverged_count": int(sum(r["diverged"] == "1" for r in rows)),
        "single_start": _bin_table(spec, _columns(rows, spec, single_start=True)),
        "stable_starts_histogram": [int((n_stable_starts == j).sum()) for j in range(k + 1)],
        "median_velocity_all_m_s": float(np.median(robust["velocity"])),
        "median_start_velocity_range_m_s": float(np.median(v_range)),
        "median_start_yaw_rate_range_deg_s": float(np.median(y_range)),
    }


def _table_lines(table: dict) -> list[str]:
    lines = [
        "| bin | yaw rate deg/s | count | % of samples | velocity min / median / max m/s |",
        "|---|---|---|---|---|",
    ]
    for b in table["per_bin"]:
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
    return lines


def summary_markdown(summary: dict) -> str:
    k = summary["n_starts_per_sample"]
    single = summary["single_start"]
    hist = ", ".join(f"{j}: {c}" for j, c in enumerate(summary["stable_starts_histogram"]))
    lines = [
        f"# Sparsity study: {summary['robot']} (model {summary['model_hash']})",
        "",
        f"{summary['n_samples']} uniform random parameter vectors, each scored over {k} starts.",
        "",
        f"- **robust score ({k} starts)**: unstable {summary['unstable_count']} "
        f"({100 * summary['unstable_fraction']:.1f} %); stable outside the bins "
        f"{summary['stable_outside_bins_count']}; diverged {summary['diverged_count']}",
        f"- **single start (start 0 alone, the thesis' protocol)**: unstable "
        f"{single['unstable_count']} ({100 * single['unstable_fraction']:.1f} %); stable outside "
        f"the bins {single['stable_outside_bins_count']}",
        f"- samples by number of starts stable on their own: {hist}",
        f"- median across-start range: velocity {summary['median_start_velocity_range_m_s']:.3f}"
        f" m/s, yaw rate {summary['median_start_yaw_rate_range_deg_s']:.2f} deg/s",
        "",
        f"## Robust score ({k} starts)",
        "",
        *_table_lines(summary),
        "",
        "## Single start",
        "",
        *_table_lines(single),
    ]
    return "\n".join(lines) + "\n"


def _panel(ax, spec: RobotSpec, c: dict[str, np.ndarray], table: dict, title: str) -> None:
    edges = spec.yaw_rate_bin_edges_deg_s
    stable, bins, yaw, velocity = c["stable"], c["bin"], c["yaw"], c["velocity"]
    margin = 0.25 * (edges[-1] - edges[0])
    lo, hi = edges[0] - margin, edges[-1] + margin
    for k in range(spec.n_yaw_bins):
        ax.axvspan(edges[k], edges[k + 1], color="0.82" if k % 2 == 0 else "0.92", zorder=0)
    shown = ~stable & (yaw >= lo) & (yaw <= hi)
    ax.scatter(yaw[shown], velocity[shown], s=3, c="tab:red", alpha=0.25, lw=0, zorder=1)
    in_bin = bins >= 0
    ax.scatter(
        yaw[in_bin],
        velocity[in_bin],
        s=9,
        c=bins[in_bin],
        cmap="viridis",
        vmin=0,
        vmax=spec.n_bins - 1,
        zorder=2,
    )
    outside = stable & ~in_bin & (yaw >= lo) & (yaw <= hi)
    ax.scatter(yaw[outside], velocity[outside], s=9, c="0.3", marker="x", lw=0.6, zorder=2)
    top = max(float(velocity.max()), 0.1) * 1.15
    for b in table["per_bin"]:
        k = b["bin"]
        low, high = b["yaw_rate_range_deg_s"]
        ax.text(
            0.5 * (low + high),
            0.985,
            f"{k}\n{b['count']}\n{100 * b['fraction']:.1f}%",
            transform=ax.get_xaxis_transform(),
            ha="center",
            va="top",
            fontsize=6.5,
        )
    ax.axhline(spec.stability.min_forward_velocity_m_s, color="k", lw=0.7, ls="--")
    ax.set_xlim(lo, hi)
    ax.set_ylim(min(float(velocity.min()), 0.0) - 0.02, top)
    ax.set_xlabel(f"yaw rate (deg/s) of the heading:\n{spec.heading}", fontsize=9)
    ax.set_ylabel(
        f"forward velocity (m/s) of the reference point:\n{spec.reference_point}", fontsize=9
    )
    n_off = int((~stable & ~shown).sum())
    ax.set_title(
        f"{title}\nred = unstable: {100 * table['unstable_fraction']:.1f} % "
        f"({table['unstable_count']}; {n_off} off the x range)",
        fontsize=9,
    )


def plot_scatter(spec: RobotSpec, rows: list[dict], summary: dict, path: Path) -> None:
    """Fig. 4.1 (right), robust and single-start: velocity against yaw rate, bins shaded."""
    import matplotlib.pyplot as plt

    fig = scatter_figure(spec, rows, summary)
    write_via(path, lambda tmp: fig.savefig(tmp, dpi=120))
    plt.close(fig)


def scatter_figure(spec: RobotSpec, rows: list[dict], summary: dict):
    """The scatter's matplotlib figure: one panel per score (one when the robot has one start),
    the robot's own bins, heading and reference point."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    k = summary["n_starts_per_sample"]
    if k == 1:  # the robust score is the single start's: one panel
        fig, ax = plt.subplots(figsize=(8.5, 6))
        _panel(ax, spec, _columns(rows, spec, False), summary, "one start per sample")
    else:
        fig, axes = plt.subplots(1, 2, figsize=(15, 6), sharey=True)
        _panel(
            axes[0],
            spec,
            _columns(rows, spec, False),
            summary,
            f"robust score: median of {k} starts, stable only if every start is",
        )
        _panel(
            axes[1],
            spec,
            _columns(rows, spec, True),
            summary["single_start"],
            "single start (start 0 alone, as in the thesis)",
        )
    fig.suptitle(
        f"{spec.name}: {summary['n_samples']} uniform random CPG parameter vectors. Shaded "
        f"columns = the {spec.n_bins} yaw-rate bins (index, count, % of samples); coloured = "
        f"stable, by bin; x = stable outside the bins; dashed = speed threshold "
        f"{spec.stability.min_forward_velocity_m_s:g} m/s",
        fontsize=9,
        wrap=True,
    )
    fig.tight_layout()
    return fig


def write_report(spec: RobotSpec, out: Path) -> dict:
    """summary.json, summary.md and scatter.png from `out/samples.csv`; returns the summary."""
    rows = read_samples(out / "samples.csv")
    if not rows:
        raise InputError(f"{out / 'samples.csv'}: no samples yet")
    summary = summarise(spec, rows)
    write_atomic(out / "summary.json", json.dumps(summary, indent=2) + "\n")
    write_atomic(out / "summary.md", summary_markdown(summary))
    plot_scatter(spec, rows, summary, out / "scatter.png")
    return summary


__all__ = [
    "OUTCOME_COLUMNS",
    "check_n_samples",
    "read_samples",
    "run_sampling",
    "sample_plan",
    "summarise",
    "summary_markdown",
    "write_report",
]
