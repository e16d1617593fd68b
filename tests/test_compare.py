"""`gaitplan compare`: every (method, trial) pair, a tidy CSV, a Fig. 5.1 PNG, a summary."""

from __future__ import annotations

import csv
import sqlite3

import numpy as np
import pytest
from click.testing import CliRunner
from PIL import Image

from gaitplan.cli import main
from gaitplan.compare import make_pairs, mean_ci, plot, read_series, summary_markdown


@pytest.mark.slow
def test_compare_two_methods_two_trials(tmp_path):
    out = tmp_path / "cmp"
    args = ["compare", "--robot", "snake7", "--methods", "mc,boknn", "--trials", "2",
            "--budget", "25", "--workers", "2", "--out", str(out)]  # fmt: skip
    result = CliRunner().invoke(main, args)
    assert result.exit_code == 0, result.output
    rows = list(csv.DictReader((out / "best_per_bin.csv").open()))
    assert rows and set(rows[0]) == {"method", "trial", "evaluations", "bin", "best_velocity_m_s"}
    assert {(r["method"], r["trial"]) for r in rows} == {
        ("mc", "0"),
        ("mc", "1"),
        ("boknn", "0"),
        ("boknn", "1"),
    }
    assert {r["bin"] for r in rows} == {str(k) for k in range(15)}
    assert {r["evaluations"] for r in rows} == {"25"}
    pairs = make_pairs(["mc", "boknn"], 2, 0)
    assert len({p.seed for p in pairs}) == 4
    assert plot(read_series(out, pairs), 15, list(range(16)), tmp_path / "p.png", "t") == 16
    image = Image.open(out / "compare.png")
    assert image.width > 800 and image.height > 600
    summary = (out / "summary.md").read_text()
    assert "| mc | 2 |" in summary and "| boknn | 2 |" in summary and "coverage" in summary
    # distinct seeds per pair, all four run stores complete: re-running resumes and does nothing
    again = CliRunner().invoke(main, args)
    assert again.exit_code == 0 and (out / "summary.md").read_text() == summary


# with the Ray compare of the same pairs (tests/test_ray_jobs.py), on one worker: one compare
QD_GROUP = pytest.mark.xdist_group("ray")


@pytest.fixture(scope="module")
def one_snake7_worker():
    """One local worker process shared by the sessions of a module (start-up costs a second)."""
    from gaitplan.learn import EvaluatorFactory, LocalExecutor

    pool = LocalExecutor(EvaluatorFactory("snake7"), workers=1)
    yield pool
    pool.close()


@pytest.mark.slow
@QD_GROUP
def test_compare_runs_the_quality_diversity_methods_and_resumes_them(qd_compare):
    """cma-mae, bop-elites and gp-elites as compare pairs; the same command again with the same
    budget resumes from the stores and simulates nothing (extending a budget is
    `test_experiment_extends_to_a_larger_budget_and_keeps_its_method_options`'s)."""
    out, args, budget = qd_compare.out, qd_compare.args, qd_compare.budget
    summary = (out / "summary.md").read_text()
    assert all(f"| {m} | 1 |" in summary for m in qd_compare.methods)
    stores = sorted(out.rglob("run.sqlite"))

    def evaluations() -> list[int]:
        counts = []
        for store in stores:
            with sqlite3.connect(store) as db:
                counts.append(db.execute("SELECT COUNT(*) FROM evaluations").fetchone()[0])
        return counts

    assert len(stores) == 3 and evaluations() == [budget] * 3
    again = CliRunner().invoke(main, args)
    assert again.exit_code == 0, again.output
    assert evaluations() == [budget] * 3  # resumed, and nothing was left to do
    rows = list(csv.DictReader((out / "best_per_bin.csv").open()))
    assert {r["evaluations"] for r in rows} == {str(budget)}


class _Interrupted(Exception):
    pass


@pytest.mark.slow
@QD_GROUP
@pytest.mark.parametrize("method", ["cma-mae", "bop-elites", "gp-elites"])
def test_an_interrupted_qd_run_resumes_into_the_run_compare_made(
    tmp_path, qd_compare, evaluations, one_snake7_worker, method
):
    """A session that dies after 10 of 25 evaluations (an exception out of its progress
    callback), resumed: every evaluation once, and the evaluations and library of the
    uninterrupted run, the compare's pair with the same seed (one worker: the same asks)."""
    from gaitplan.learn import BuildSession, RunStore, resume_settings
    from gaitplan.library import load_library

    budget = qd_compare.budget
    (straight,) = [p for p in make_pairs(list(qd_compare.methods), 1, 0) if p.method == method]
    straight_dir = qd_compare.out / "runs" / straight.name
    store = RunStore.open(straight_dir)
    seed = resume_settings(store).seed
    store.close()
    pool = one_snake7_worker

    def interrupt(done, rate, best):
        if done >= 10:
            raise _Interrupted

    run_dir = tmp_path / "interrupted"
    with BuildSession.start(
        "snake7", method, budget, seed=seed, run_dir=run_dir, executor=pool
    ) as session:
        with pytest.raises(_Interrupted):
            session.run(interrupt)
    while pool.n_pending:  # the job in flight dies with the session, as under kill -9
        pool.wait_any()
    n_before = len(evaluations(run_dir))
    assert 10 <= n_before < budget and not (run_dir / "library.json").exists()
    with BuildSession.resume(run_dir, executor=pool) as session:
        resumed = session.run()
    assert resumed.n_replayed == n_before and resumed.n_evaluated == budget - n_before
    assert [r[0] for r in evaluations(run_dir)] == list(range(budget))
    assert evaluations(run_dir) == evaluations(straight_dir)
    assert resumed.library.gaits == load_library(straight_dir / "library.json").gaits
    assert resumed.library.provenance.evaluations_used == budget


def test_later_trials_alone_are_the_pairs_of_the_whole_experiment():
    """--first-trial K runs trials K.. with the seeds the full experiment gives them."""
    whole = make_pairs(["gp-elites", "cma-mae"], 10, 3)
    later = make_pairs(["gp-elites", "cma-mae"], 10, 3, first_trial=5)
    assert later == whole[10:] and [p.name for p in later[:2]] == ["gp-elites-t5", "cma-mae-t5"]


def test_confidence_bands_are_ordered():
    rng = np.random.default_rng(0)
    samples = rng.normal(1.0, 0.3, (10, 5))
    mean, lo, hi = mean_ci(samples)
    assert (lo <= mean).all() and (mean <= hi).all() and (hi - lo > 0).all()
    wide = mean_ci(samples, level=0.99)
    assert (wide[2] - wide[1] > hi - lo).all()


def test_summary_says_which_methods_still_rise_in_the_last_quarter():
    def row(method, trial, evaluations, velocity):
        return {"method": method, "trial": trial, "evaluations": evaluations, "bin": 0,
                "best_velocity_m_s": velocity}  # fmt: skip

    rows = []
    for e in (25, 50, 75, 100):
        # "flat" stops improving at 50; "rising" doubles over the last quarter in one trial
        rows += [row("flat", t, e, min(e, 50) / 100) for t in (0, 1)]
        rows += [row("rising", 0, e, e / 100 if e <= 75 else 1.5), row("rising", 1, e, 0.5)]
        rows.append(row("never", 0, e, ""))
    lines = summary_markdown(rows, 1, "t").splitlines()
    table = {line.split(" | ")[0]: line for line in lines if " since " in line}
    assert table["| flat"].endswith("| +0 % since 75 | 0 of 2 |")
    # mean over trials 0.625 -> 1.0 (trial 0: 0.75 -> 1.5, trial 1 flat at 0.5)
    assert table["| rising"].endswith("| +60 % since 75 | 1 of 2 |")
    assert table["| never"].endswith("| none (0 throughout) since 75 | 0 of 1 |")


@pytest.mark.slow
def test_experiment_extends_to_a_larger_budget_and_keeps_its_method_options(tmp_path):
    from gaitplan.compare import run_experiment
    from gaitplan.errors import InputError
    from gaitplan.learn import BOkNNOptions, RunStore, resume_settings

    out = tmp_path / "cmp"
    options = BOkNNOptions(gp_transfer_bins=1)
    pairs = run_experiment("snake7", ["boknn"], 1, 25, out, 2, 0, None, options)
    first = read_series(out, pairs)
    store = RunStore.open(out / "runs" / "boknn-t0")
    assert resume_settings(store).options == options  # stored with the run, used on resume
    store.close()
    run_experiment("snake7", ["boknn"], 1, 50, out, 2, 0, None, options)
    extended = read_series(out, pairs)
    assert {r["evaluations"] for r in extended} == {25, 50}
    assert [r for r in extended if r["evaluations"] == 25] == first  # same prefix
    with pytest.raises(InputError, match="budget 25 is below the 50 of the run in"):
        run_experiment("snake7", ["boknn"], 1, 25, out, 2, 0, None, options)
    with pytest.raises(InputError, match="other method options"):
        run_experiment("snake7", ["boknn"], 1, 50, out, 2, 0, None, BOkNNOptions())


def test_plot_bands_are_the_trials_range_below_three_and_never_below_zero():
    from gaitplan.compare.report import plot_band

    two = np.array([[0.0, 0.5, 0.9], [1.0, 0.6, 0.9]])  # a t-interval here would reach -2.7
    mean, lo, hi, name = plot_band(two)
    assert np.array_equal(lo, two.min(axis=0)) and np.array_equal(hi, two.max(axis=0))
    assert name == "range of the 2 trials" and np.allclose(mean, [0.5, 0.55, 0.9])
    four = np.array([[0.0, 0.5], [0.0, 0.6], [0.0, 0.7], [1.2, 0.8]])
    mean, lo, hi, name = plot_band(four)
    t_mean, t_lo, t_hi = mean_ci(four)
    assert t_lo[0] < 0 and lo[0] == 0.0 and lo[1] == t_lo[1] and np.array_equal(hi, t_hi)
    assert name.startswith("90 % t-interval")
