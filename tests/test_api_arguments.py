"""Issue 35: every public function checks its arguments at the door and raises the project's
errors (one line naming the argument), never a raw TypeError/ValueError from inside; batch
evaluation works in bounded chunks. Listed cases, then hypothesis over wrong-typed values."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import gaitplan
from gaitplan import api
from gaitplan.errors import GaitplanError, InputError

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "scenarios" / "goal8.yaml"
LIBRARY = ROOT / "libraries" / "snake7_boknn.json"
GOOD = dict(name="x", robot="snake7", start=(0, 0, 0), goal=(1, 1, 0.3), bounds=(-2, 2, -2, 2))


def build_with(method_options):
    return api.build_library(method="bo", budget=5, method_options=method_options)


CASES = [  # (id, call, the argument the message names)
    ("solve-int", lambda: api.solve(123), "scenario"),
    ("solve-none", lambda: api.solve(None), "scenario"),
    ("solve-bytes", lambda: api.solve(b"scenarios/goal8.yaml"), "scenario"),
    ("solve-library-int", lambda: api.solve(SCENARIO, library=123), "library"),
    ("solve-progress", lambda: api.solve(SCENARIO, progress=5), "progress"),
    ("evaluate-robot-int", lambda: api.evaluate_gait(123), "robot"),
    ("evaluate-params-text", lambda: api.evaluate_gait("snake7", "abc"), "params"),
    ("evaluate-params-value", lambda: api.evaluate_gait("snake7", {"nu": "fast"}), "params"),
    ("evaluate-params-key", lambda: api.evaluate_gait("snake7", {1: 1.0}), "params"),
    ("evaluate-seed", lambda: api.evaluate_gait("snake7", seed="0"), "seed"),
    ("evaluate-world", lambda: api.evaluate_gait("snake7", world=9.81), "world"),
    ("gaits-no-rows", lambda: api.evaluate_gaits("snake7", np.zeros((0, 9)), []), "params"),
    ("gaits-seeds-none", lambda: api.evaluate_gaits("snake7", np.zeros((1, 9)), None), "seeds"),
    ("gaits-params-dict", lambda: api.evaluate_gaits("snake7", {"nu": 1}, [0]), "params"),
    ("load-library-int", lambda: gaitplan.load_library(123), None),
    ("load-library-spec", lambda: gaitplan.load_library(LIBRARY, spec=3.5), "spec"),
    ("load-robot-int", lambda: api.load_robot(123), "robot"),
    ("load-robot-empty", lambda: api.load_robot(""), "robot"),
    ("load-scenario-int", lambda: gaitplan.load_scenario(123), None),
    ("library-frame-int", lambda: api.library_frame(123), "library"),
    ("add-switches-int", lambda: api.add_switches(123), "library"),
    ("add-switches-out", lambda: api.add_switches(LIBRARY, out=5), "out"),
    ("build-robot-int", lambda: api.build_library(robot=7, method="mc", budget=5), "robot"),
    ("build-options-list", lambda: build_with([1]), "method_options"),
    ("build-options-text", lambda: build_with({"kappa": "x"}), "method_options"),
    ("build-options-unknown", lambda: build_with({"k": 1}), "method_options"),
    ("build-options-range", lambda: build_with({"hyperopt_growth": 1}), "method_options"),
    ("build-run-dir-int", lambda: api.build_library(method="mc", budget=5, run_dir=123), "run_dir"),
    ("build-progress", lambda: api.build_library(method="mc", budget=5, progress=5), "progress"),
    ("build-switches", lambda: api.build_library(method="mc", budget=5, switches="no"), "switches"),
    (
        "build-archive-int",
        lambda: api.build_library(method="mc", budget=5, archive_out=5),
        "archive_out",
    ),
    ("export-archive-int", lambda: api.export_archive(5, "a.json"), "run_dir"),
    ("export-archive-out", lambda: api.export_archive("runs/x", None), "out"),
    ("scenario-start", lambda: api.make_scenario(**{**GOOD, "start": ("a", 0, 0)}), "start"),
    ("scenario-goal-size", lambda: api.make_scenario(**{**GOOD, "goal": (1, 1)}), "goal"),
    ("scenario-obstacles", lambda: api.make_scenario(**GOOD, obstacles=[(0, 0, 1)]), "obstacles"),
    ("recording-none", lambda: api.write_recording(None, "x.rrd"), "solution"),
    ("sample-out-int", lambda: api.sample("snake7", 5, 123), "out_dir"),
    ("compare-world", lambda: api.compare_methods("snake7", "mc", 1, 25, "c", world=1), "world"),
    (
        "benchmark-str",
        lambda: api.benchmark(str(SCENARIO), "random-cpg", "astar", "b"),
        "scenarios",
    ),
]


@pytest.mark.parametrize("call, parameter", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_wrong_arguments_raise_the_project_s_errors_at_the_door(
    tmp_path, monkeypatch, call, parameter
):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(GaitplanError) as exc:
        call()
    assert "\n" not in str(exc.value) and len(str(exc.value)) < 300
    if parameter is not None:
        assert isinstance(exc.value, InputError) and exc.value.parameter == parameter, exc.value
    assert list(tmp_path.iterdir()) == []  # refused before anything was written


@pytest.mark.slow
def test_a_large_batch_is_simulated_in_bounded_chunks_with_the_same_outcomes(snake7, monkeypatch):
    from gaitplan import arguments

    # chunks of 4 rows instead of 64: the same code path, 7 simulations instead of 67
    monkeypatch.setattr(arguments, "MAX_ROWS_PER_CHUNK", 4)
    rows = arguments.MAX_ROWS_PER_CHUNK + 3  # the last 3 rows run in a second chunk
    params = np.repeat(snake7.default_params[None, :], rows, axis=0)
    outcomes = api.evaluate_gaits("snake7", params, list(range(rows)))
    assert len(outcomes) == rows
    for seed in (0, rows - 1):  # MuJoCo's solver warm start differs with the batch: 1e-6
        alone = api.evaluate_gait("snake7", seed=seed)
        assert outcomes[seed].forward_velocity_m_s == pytest.approx(
            alone.forward_velocity_m_s, rel=1e-6
        )
        assert outcomes[seed].yaw_rate_deg_s == pytest.approx(alone.yaw_rate_deg_s, abs=1e-6)


# ---------------------------------------------------------------- hypothesis

FUZZ = settings(
    max_examples=60,
    database=None,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)
wrong = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(),
    st.floats(),
    st.binary(max_size=8),
    st.text(max_size=8),
    st.lists(st.one_of(st.integers(), st.text(max_size=3), st.none()), max_size=4),
    st.dictionaries(
        st.one_of(st.integers(), st.text(max_size=3)),
        st.one_of(st.text(max_size=3), st.none()),
        max_size=3,
    ),
)


def _project_error_or_result(call) -> None:
    try:
        call()
    except GaitplanError as exc:
        assert "\n" not in str(exc)


@FUZZ
@given(wrong)
def test_fuzzed_robots_and_libraries_give_a_result_or_the_project_s_error(tmp_path, value):
    _project_error_or_result(lambda: api.load_robot(value))
    _project_error_or_result(lambda: api.library_frame(value))
    _project_error_or_result(lambda: gaitplan.load_library(LIBRARY, spec=value))


@FUZZ
@given(
    st.sampled_from(["name", "robot", "start", "goal", "bounds", "obstacles", "library", "seed"]),
    wrong,
)
def test_fuzzed_scenarios_in_code_give_a_scenario_or_the_project_s_error(key, value):
    _project_error_or_result(lambda: api.make_scenario(**{**GOOD, key: value}))


@FUZZ
@given(st.sampled_from(["params", "seeds", "world"]), wrong)
def test_fuzzed_batch_arguments_never_raise_raw_exceptions(key, value):
    arguments = {"params": [[0.0] * 9], "seeds": [0], "world": None, key: value}
    if key != "params":
        arguments["params"] = [[np.nan] * 9]  # refused at the door however the rest is
    _project_error_or_result(lambda: api.evaluate_gaits("snake7", **arguments))
