"""The sparsity study: resumable, deterministic, and its summary counts add up."""

from __future__ import annotations

import json

import pytest
from click.testing import CliRunner

from gaitplan.cli import main
from gaitplan.errors import InputError
from gaitplan.evaluate.sampling import read_samples, run_sampling, sample_plan


@pytest.mark.slow
def test_sample_run_resumes_and_reports(superball, tmp_path):
    out = tmp_path / "study"
    csv_path = run_sampling(superball, 6, 7, out, workers=2, chunk=2)
    full = {r["index"]: r for r in read_samples(csv_path)}
    assert sorted(full, key=int) == [str(i) for i in range(6)]
    # lose the last chunk as an interrupted run would; the rerun redoes only that
    lines = csv_path.read_text().splitlines(keepends=True)
    csv_path.write_text("".join(lines[:-2]))
    run_sampling(superball, 6, 7, out, workers=1, chunk=2)
    resumed = {r["index"]: r for r in read_samples(csv_path)}
    assert resumed == full  # same samples, same seeds, same outcomes
    params, _ = sample_plan(superball, 6, 7)
    assert float(full["3"]["A_C"]) == pytest.approx(params[3, 3], rel=1e-6)
    with pytest.raises(InputError, match="different study"):
        run_sampling(superball, 7, 7, out, workers=1)

    result = CliRunner().invoke(
        main,
        [
            "sample",
            "--robot",
            "superball",
            "-n",
            "6",
            "--seed",
            "7",
            "--out",
            str(out),
            "--workers",
            "1",
        ],
    )
    assert result.exit_code == 0, result.output
    summary = json.loads((out / "summary.json").read_text())
    assert summary["n_samples"] == 6
    in_bins = sum(b["count"] for b in summary["per_bin"])
    stable = summary["n_samples"] - summary["unstable_count"]
    assert in_bins + summary["stable_outside_bins_count"] == stable
    assert (out / "scatter.png").stat().st_size > 10_000
    assert "unstable" in (out / "summary.md").read_text()


@pytest.mark.slow  # over a second: kept out of the fast loop
def test_scatter_carries_the_robots_own_bins_heading_and_panels(snake7, tmp_path):
    from gaitplan.evaluate.sampling import scatter_figure, summarise

    rows = read_samples(run_sampling(snake7, 3, 0, tmp_path / "study", workers=1))
    fig = scatter_figure(snake7, rows, summarise(snake7, rows))
    assert snake7.n_starts == 1 and len(fig.axes) == 1  # one start: one panel, not two alike
    assert f"the {snake7.n_bins} yaw-rate bins" in fig.texts[0].get_text() and snake7.n_bins == 15
    assert snake7.heading in fig.axes[0].get_xlabel()
    assert snake7.reference_point in fig.axes[0].get_ylabel()
