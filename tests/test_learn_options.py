"""Each method's own options and the method registry: stored as a run's identity, read back from
stores of every age, and what the CLI lists and accepts."""

from __future__ import annotations

import json
import sqlite3
from dataclasses import dataclass

import numpy as np
import pytest
from click.testing import CliRunner

from gaitplan.cli import main
from gaitplan.errors import InputError
from gaitplan.learn import (
    METHODS,
    BOkNNOptions,
    BuildSettings,
    MethodOptions,
    Optimizer,
    RunStore,
    resume_settings,
    start_run,
)
from gaitplan.learn.gp_elites import GPElitesOptions

# The one bag of every method's knobs that stores held before each method had its own options
# (gaitplan before this change), here with three knobs changed from their defaults.
FLAT_BAG = {
    "n_neighbors": 5, "n_candidates": 1000, "n_biased_candidates": 16, "rejection_batch": 256,
    "rejection_max_draws": 1024, "local_scale": 0.08, "uniform_share": 0.25, "kappa": 1.0,
    "min_gp_points": 4, "max_gp_points": 150, "max_hyperopt_points": 40, "hyperopt_growth": 3.0,
    "gp_transfer_bins": 1, "anchor_transfer_bins": 0, "gp_elites_n_initial": 6,
    "gp_elites_explore_every": 0,
}  # fmt: skip


def _stored(tmp_path, method: str, options: dict | None) -> RunStore:
    """A store of `method` whose meta holds `options` as written (None: no options key)."""
    store = start_run(BuildSettings("snake7", method, 10, 0, str(tmp_path / "l.json")), tmp_path)
    store.close()
    with sqlite3.connect(tmp_path / "run.sqlite") as db:
        if options is None:
            db.execute("DELETE FROM meta WHERE key = 'options'")
        else:
            db.execute("UPDATE meta SET value = ? WHERE key = 'options'", (json.dumps(options),))
    return RunStore.open(tmp_path)


@pytest.mark.parametrize(
    "method, options, expected",
    [
        ("boknn", FLAT_BAG, BOkNNOptions(gp_transfer_bins=1)),
        ("gp-elites", FLAT_BAG, GPElitesOptions(n_initial=6, explore_every=0)),  # old names
        ("mc", FLAT_BAG, MethodOptions()),
        ("boknn", None, BOkNNOptions()),  # stores from before options were stored
        ("gp-elites", {"n_initial": 4, "explore_every": 2}, GPElitesOptions(4, 2)),  # today's
    ],
)
def test_stores_of_every_age_resume_with_the_method_s_own_options(
    tmp_path, method, options, expected
):
    store = _stored(tmp_path, method, options)
    try:
        assert resume_settings(store).options == expected
    finally:
        store.close()


def test_a_new_store_records_only_the_knobs_its_method_reads(tmp_path):
    store = start_run(
        BuildSettings("snake7", "gp-elites", 10, 0, "l.json", GPElitesOptions(explore_every=0)),
        tmp_path,
    )
    try:
        assert store.meta()["options"] == {"n_initial": 10, "explore_every": 0}
    finally:
        store.close()


def test_options_of_another_method_or_out_of_range_are_refused_naming_method_options():
    with pytest.raises(InputError, match="method_options of method bo must be BOOptions") as e:
        BuildSettings("snake7", "bo", 10, 0, "l.json", BOkNNOptions())
    assert e.value.parameter == "method_options"
    with pytest.raises(InputError, match=r"method_options: hyperopt_growth must be > 1, got 1"):
        BOkNNOptions(hyperopt_growth=1.0)
    options = METHODS["boknn"].Options.parse({"kappa": 0.3, "n_neighbors": 7.0}, "boknn")
    assert options == BOkNNOptions(kappa=0.3, n_neighbors=7)
    assert isinstance(options.n_neighbors, int)
    with pytest.raises(InputError, match="method_options: n_neighbors must be an integer"):
        METHODS["boknn"].Options.parse({"n_neighbors": 2.5}, "boknn")
    with pytest.raises(InputError, match="'kappa' is not an option of method mc; it has none"):
        METHODS["mc"].Options.parse({"kappa": 1.0}, "mc")


@dataclass(frozen=True)
class EliteStepOptions(MethodOptions):
    sigma: float = 0.1  # σ of the Gaussian step from bin k's fastest gait (unit cube)

    def __post_init__(self) -> None:
        self.require("sigma", 0 < self.sigma <= 1, "in (0, 1]")


class EliteSteps(Optimizer):
    """Node k steps from bin k's fastest stable gait (uniform while the bin is empty): a
    method declared here alone, as a plugin or a new module declares its own."""

    name = "elite-steps"
    summary = "Gaussian steps from each bin's fastest gait"
    Options = EliteStepOptions

    def _ask_unit(self, node, rng):
        X, y = self.channels.subscribe((node,))
        if len(y) == 0:
            return rng.uniform(size=self.box.dim)
        return np.clip(X[int(np.argmax(y))] + rng.normal(0, self.options.sigma, self.box.dim), 0, 1)


@pytest.mark.slow
def test_a_method_declared_in_its_own_module_is_listed_built_stored_and_resumed(
    tmp_path, monkeypatch
):
    """Registering the method is all it takes: the CLI lists it and its knob, builds with it
    (real MuJoCo evaluations), stores its options with the run and refuses other ones on
    resume."""
    from gaitplan.learn import register_method

    monkeypatch.setitem(METHODS, EliteSteps.name, EliteSteps)  # undone after the test
    register_method(EliteSteps)
    runner = CliRunner()
    help_text = " ".join(runner.invoke(main, ["build-library", "--help"]).output.split())
    assert "elite-steps: Gaussian steps from each bin's fastest gait" in help_text
    assert "elite-steps: sigma=0.1" in help_text
    run_dir = tmp_path / "run"
    build = ["build-library", "--method", "elite-steps", "--budget", "4", "--workers", "1"]
    built = runner.invoke(
        main, build + ["--method-options", "sigma=0.2", "--run-dir", str(run_dir), "--quiet",
                       "--no-switches"],
    )  # fmt: skip
    assert built.exit_code == 0, built.output
    store = RunStore.open(run_dir)
    assert store.meta()["options"] == {"sigma": 0.2} and store.count() == 4
    store.close()
    resume = ["build-library", "--resume", str(run_dir), "--no-switches", "--quiet"]
    other = runner.invoke(main, resume + ["--method-options", "sigma=0.3"])
    assert other.exit_code == 1 and "the run was made with other method options" in other.output
    bad = runner.invoke(main, resume + ["--method-options", "sigma=2"])
    assert bad.output.strip() == "error: --method-options: sigma must be in (0, 1], got 2.0"
    same = runner.invoke(main, resume + ["--method-options", "sigma=0.2"])
    assert same.exit_code == 0 and "(4 replayed)" in same.output
