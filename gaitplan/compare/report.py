"""Comparison outputs: tidy CSV, a Fig. 5.1-style PNG, and a markdown summary with QD metrics.

Aggregate = QD score = sum over bins of the best velocity found (a bin with nothing stable yet
counts 0); coverage = fraction of bins filled. The summary's ± is the 90 % t-interval over
trials; the plots' bands are that interval (cut at 0) from 3 trials on, the trials' range below.
"""

from __future__ import annotations

import csv
import io
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy import stats  # noqa: E402

from gaitplan.files import read_text, write_atomic, write_via  # noqa: E402

CSV_COLUMNS = ("method", "trial", "evaluations", "bin", "best_velocity_m_s")
RISING_FRACTION = 0.01  # a trial whose aggregate rose more than 1 % over the last quarter


def write_tidy_csv(rows: list[dict], path: Path) -> None:
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=CSV_COLUMNS)
    writer.writeheader()
    writer.writerows(rows)
    write_atomic(path, buffer.getvalue())


def read_tidy_csv(path: Path) -> list[dict]:
    """Rows written by `write_tidy_csv`, with trial, evaluations and bin as integers."""
    with io.StringIO(read_text(path), newline="") as f:
        return [
            {
                **r,
                "trial": int(r["trial"]),
                "evaluations": int(r["evaluations"]),
                "bin": int(r["bin"]),
            }
            for r in csv.DictReader(f)
        ]


def curves(rows: list[dict], n_bins: int) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """method -> (evaluations ``(T,)``, best velocity ``(trials, T, n_bins)`` with 0 = none)."""
    out = {}
    for method in dict.fromkeys(r["method"] for r in rows):
        mine = [r for r in rows if r["method"] == method]
        evals = np.array(sorted({r["evaluations"] for r in mine}))
        trials = sorted({r["trial"] for r in mine})
        v = np.zeros((len(trials), len(evals), n_bins))
        ti = {t: i for i, t in enumerate(trials)}
        ei = {e: i for i, e in enumerate(evals)}
        for r in mine:
            if r["best_velocity_m_s"] not in ("", None):
                v[ti[r["trial"]], ei[r["evaluations"]], r["bin"]] = float(r["best_velocity_m_s"])
        out[method] = (evals, v)
    return out


def mean_ci(samples: np.ndarray, level: float = 0.90) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Mean and `level` t-interval over axis 0 (lo <= mean <= hi; zero width for one trial)."""
    n = samples.shape[0]
    mean = samples.mean(axis=0)
    if n < 2:
        return mean, mean.copy(), mean.copy()
    half = stats.t.ppf(0.5 + level / 2, n - 1) * samples.std(axis=0, ddof=1) / math.sqrt(n)
    return mean, mean - half, mean + half


T_INTERVAL_MIN_TRIALS = 3  # with 2 trials a 90 % t-interval is ±6.3 standard errors: show the range


def plot_band(samples: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, str]:
    """Mean over trials (axis 0) and the band the plots draw: the 90 % t-interval of the mean,
    cut at 0 m/s (a best velocity is never negative), from `T_INTERVAL_MIN_TRIALS` trials on;
    the range of the trials below that. The last item names the band for the caption."""
    n = samples.shape[0]
    if n >= T_INTERVAL_MIN_TRIALS:
        mean, lo, hi = mean_ci(samples)
        return mean, np.maximum(lo, 0.0), hi, "90 % t-interval of the mean (cut at 0)"
    mean = samples.mean(axis=0)
    return mean, samples.min(axis=0), samples.max(axis=0), f"range of the {n} trials"


def plot(rows: list[dict], n_bins: int, bin_labels, path: Path, title: str) -> int:
    """Fig. 5.1 layout: aggregate top-left, then one panel per bin. Returns the panel count."""
    data = curves(rows, n_bins)
    n_panels = n_bins + 1
    cols = 4
    rows_n = math.ceil(n_panels / cols)
    fig, axes = plt.subplots(rows_n, cols, figsize=(4 * cols, 2.8 * rows_n), squeeze=False)
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    bands: dict[str, str] = {}
    for idx in range(rows_n * cols):
        ax = axes[idx // cols][idx % cols]
        if idx >= n_panels:
            ax.axis("off")
            continue
        for c, (method, (evals, v)) in enumerate(data.items()):
            series = v.sum(axis=2) if idx == 0 else v[:, :, idx - 1]
            mean, lo, hi, band = plot_band(series)
            bands[method] = f"{method}: {v.shape[0]} trials, band = {band}"
            ax.plot(evals, mean, color=colors[c % len(colors)], label=method, lw=1.5)
            ax.fill_between(evals, lo, hi, color=colors[c % len(colors)], alpha=0.2)
        if idx == 0:
            ax.set_title("aggregate: sum of best velocity over bins (m/s)", fontsize=9)
            ax.legend(fontsize=7)
        else:
            k = idx - 1
            ax.set_title(f"bin {k}: {bin_labels[k]}", fontsize=9)
        ax.set_xlabel("evaluations", fontsize=8)
        ax.set_ylabel("QD score (m/s)" if idx == 0 else "best velocity (m/s)", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(alpha=0.3)
    fig.suptitle(title)
    caption = "line = mean over trials; " + "; ".join(bands.values())
    fig.text(0.5, 0.005, caption, ha="center", va="bottom", fontsize=8, wrap=True)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    write_via(path, lambda tmp: fig.savefig(tmp, dpi=90))
    plt.close(fig)
    return n_panels


def last_quarter(evals: np.ndarray, aggregate: np.ndarray) -> tuple[int, float, int]:
    """How much a method still gained over the last quarter of its budget.

    aggregate ``(trials, T)`` at ``evals``. The quarter starts at the last record at or before
    3/4 of the final evaluation count. Returns (that start, the mean aggregate's relative gain
    since it — inf when it started at 0, nan when it is 0 throughout — and the number of trials
    whose own aggregate rose by more than `RISING_FRACTION`).
    """
    start = max(int(np.searchsorted(evals, 0.75 * evals[-1], side="right")) - 1, 0)
    before, after = aggregate[:, start], aggregate[:, -1]
    mean_before, mean_after = before.mean(), after.mean()
    if mean_before > 0:
        gain = mean_after / mean_before - 1.0
    else:
        gain = math.inf if mean_after > 0 else math.nan
    rising = int((after > before * (1.0 + RISING_FRACTION)).sum())
    return int(evals[start]), float(gain), rising


def _gain_text(gain: float) -> str:
    if math.isinf(gain):
        return "from 0"
    return "none (0 throughout)" if math.isnan(gain) else f"{100 * gain:+.0f} %"


def summary_markdown(rows: list[dict], n_bins: int, title: str) -> str:
    data = curves(rows, n_bins)
    finals = {m: v[:, -1, :] for m, (_, v) in data.items()}
    best_final = max(f.sum(axis=1).mean() for f in finals.values())
    lines = [
        f"# {title}",
        "",
        "Aggregate = QD score = sum over bins of the best stable forward velocity (m/s; empty bin = 0).",
        "Coverage = fraction of bins with a stable gait. ± is the 90 % t-interval half-width over trials.",
        "Last quarter: the mean aggregate's gain from the last record at or before 3/4 of the budget "
        f"to the end, and how many trials still rose by more than {100 * RISING_FRACTION:.0f} % "
        "(a levelled-off method has a small gain and few rising trials).",
        "",
        "| method | trials | final aggregate (QD score) | coverage "
        "| evaluations to 90 % of best final aggregate | last-quarter gain | trials still rising |",
        "|---|---|---|---|---|---|---|",
    ]
    for method, (evals, v) in data.items():
        agg = v.sum(axis=2)
        mean, lo, hi = mean_ci(agg)
        cover = (v[:, -1, :] > 0).mean()
        reach = np.nonzero(mean >= 0.9 * best_final)[0]
        reach_txt = str(evals[reach[0]]) if len(reach) else f"not within {evals[-1]}"
        start, gain, rising = last_quarter(evals, agg)
        lines.append(
            f"| {method} | {v.shape[0]} | {mean[-1]:.2f} ± {(hi[-1] - lo[-1]) / 2:.2f} | "
            f"{100 * cover:.0f} % | {reach_txt} | {_gain_text(gain)} since {start} | "
            f"{rising} of {v.shape[0]} |"
        )
    lines += ["", "Final best velocity per bin (mean over trials, m/s):", ""]
    lines.append("| method | " + " | ".join(f"bin {k}" for k in range(n_bins)) + " |")
    lines.append("|---|" + "---|" * n_bins)
    for method, f in finals.items():
        lines.append(f"| {method} | " + " | ".join(f"{x:.2f}" for x in f.mean(axis=0)) + " |")
    return "\n".join(lines) + "\n"
