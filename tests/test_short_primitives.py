"""Short primitives (library schema version 4): measured as the evaluator measures a gait, read
back validated, planned with by the A* (gait and duration) and executed as planned."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from click.testing import CliRunner

from gaitplan.cli import main
from gaitplan.errors import InputError, LibraryFormatError, PlannerError
from gaitplan.library import load_library
from gaitplan.library.lattice import library_lattice, parse_lattice
from gaitplan.library.mprim import library_mprim, parse_mprim
from gaitplan.library.short_primitives import add_short_primitives
from gaitplan.plan import PlanningProblem, SolveRequest, library_controls, load_scenario, solve

# one worker builds the module's library fixture once (`--dist loadgroup`)
pytestmark = pytest.mark.xdist_group("short-primitives")
LIBRARY = "libraries/snake7_boknn.json"  # schema version 2 (a pair table, no from-rest row)
DURATIONS_S = (0.24, 0.5)


@pytest.fixture(scope="module")
def short_library(tmp_path_factory):
    """The shipped snake7 library with short primitives of 0.24 and 0.5 s, and its file."""
    library = add_short_primitives(load_library(LIBRARY), DURATIONS_S, workers=1)
    path = tmp_path_factory.mktemp("short") / "snake7_short.json"
    library.save(path)
    return library, path


def test_the_main_duration_is_measured_exactly_as_the_evaluator_measures_it(snake_evaluator):
    """`steady_transitions` over the primitive's own duration is the evaluation's transition,
    bit for bit; a 0.5 s primitive of a straight gait covers about half of a 1 s one."""
    gait = load_library(LIBRARY).gaits[7]  # the straight bin
    outcome = snake_evaluator.evaluate(np.array(gait.params), seed=11)
    half, whole = snake_evaluator.steady_transitions(np.array(gait.params), 11, (0.5, 1.0))
    assert whole == outcome.transition
    assert half.duration_s == 0.5
    assert 0.4 < half.dx_m / whole.dx_m < 0.6
    assert abs(half.dtheta_rad) < abs(whole.dtheta_rad) + 0.02


def test_a_version_4_library_round_trips_and_keeps_its_gaits_and_table(short_library):
    library, path = short_library
    back = load_library(path)
    assert back == library and back.schema_version == 4
    original = load_library(LIBRARY)
    assert back.gaits == original.gaits and back.switch == original.switch
    table = back.short_primitives
    assert table.durations_s == DURATIONS_S and len(table.transitions) == len(back.gaits)
    for gait, row in zip(back.gaits, table.transitions):
        assert [t.duration_s for t in row] == list(DURATIONS_S)
        # a gait turns the same way over a short primitive as over its whole one
        if abs(gait.transition.dtheta_rad) > 0.2:
            assert math.copysign(1, row[0].dtheta_rad) == math.copysign(
                1, gait.transition.dtheta_rad
            )
    assert len(back.primitives()) == 3 * len(back.gaits)


@pytest.mark.parametrize(
    "mutate, fragment",
    [
        (lambda d: d["short_primitives"].update(durations_s=[0.5, 0.24]), "ascending"),
        (lambda d: d["short_primitives"].update(durations_s=[0.24, 1.0]), "shorter than"),
        (lambda d: d["short_primitives"]["transitions"].pop(), "one per gait"),
        (
            lambda d: d["short_primitives"]["transitions"][2].pop(),
            "short_primitives.transitions[2]",
        ),
        (
            lambda d: d["short_primitives"]["transitions"][0][1].update(duration_s=0.48),
            "short_primitives.transitions[0][1].duration_s",
        ),
        (lambda d: d.update(schema_version=2), "short_primitives is not part of schema_version 2"),
        (lambda d: d.pop("short_primitives"), "short_primitives is missing"),
    ],
)
def test_malformed_short_primitives_are_refused_by_key(short_library, tmp_path, mutate, fragment):
    _, path = short_library
    d = json.loads(path.read_text())
    mutate(d)
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(d))
    with pytest.raises(LibraryFormatError) as err:
        load_library(bad)
    assert fragment in str(err.value) and "\n" not in str(err.value)


def test_durations_the_rollouts_cannot_sample_are_refused():
    library = load_library(LIBRARY)
    for durations, fragment in (
        ((0.25,), "whole number of 0.02 s"),
        ((1.0,), "[0.05, 1)"),
        ((), "one or more"),
    ):
        with pytest.raises(InputError, match="durations") as err:
            add_short_primitives(library, durations, workers=1)
        assert fragment in str(err.value)


def test_cli_add_short_primitives_refuses_bad_input_in_one_line(tmp_path):
    runner = CliRunner()
    for args in (
        ["--durations", "a"],
        ["--durations", "0.25"],
        ["--out", LIBRARY],  # never overwrites its input
    ):
        out = ["--out", str(tmp_path / "x.json")] if "--out" not in args else []
        result = runner.invoke(main, ["library", "add-short-primitives", LIBRARY, *out, *args])
        assert result.exit_code == 1, result.output
        assert len(result.output.strip().splitlines()) == 1 and "error:" in result.output
    assert not (tmp_path / "x.json").exists()


def _solve(path, scenario_path: str, **options):
    scenario = load_scenario(scenario_path)
    problem = PlanningProblem.of(scenario, library_controls(scenario, str(path)))
    return solve(problem, SolveRequest.of(problem, **options)).result


@pytest.mark.slow
def test_the_astar_plans_gait_and_duration_and_the_plan_runs_as_planned(short_library):
    """goal1 with short primitives: a plan with a short segment, shorter than the 1 s-only plan,
    executed open-loop exactly where the planner's rollouts ended; with durations primitive the
    plan has whole primitives only."""
    _, path = short_library
    r = _solve(path, "scenarios/goal1.yaml")
    assert r.status == "solved" and r.executed.reached_goal and not r.executed.collided
    durations = [d for _, d in r.plan]
    assert any(d in DURATIONS_S for d in durations) and set(durations) <= {*DURATIONS_S, 1.0}
    assert np.allclose(r.executed.trajectory[-1][:2], r.waypoints[-1][:2], atol=1e-9)
    whole = _solve(path, "scenarios/goal1.yaml", durations="primitive")
    assert {d for _, d in whole.plan} == {1.0} and whole.executed.reached_goal
    assert sum(durations) < sum(d for _, d in whole.plan)


def test_a_closed_loop_executor_plans_whole_primitives_only(short_library):
    _, path = short_library
    scenario = load_scenario("scenarios/goal1.yaml")
    problem = PlanningProblem.of(scenario, library_controls(scenario, str(path)))
    request = SolveRequest.of(problem, executor="replan")
    assert request.options.get("durations") == "primitive"
    with pytest.raises(PlannerError, match="durations: executor replan decides once per"):
        SolveRequest.of(problem, executor="replan", durations="all")


def test_lattice_exports_hold_every_gait_at_every_duration(short_library):
    library, _ = short_library
    n = len(library.gaits)
    mprim = parse_mprim(library_mprim(library, 0.05, 16).text())
    per_angle = [p for p in mprim.primitives if p.start_angle_c == 0]
    assert [p.prim_id for p in per_angle] == list(range(3 * n))
    lattice = library_lattice(library, 0.05, 16)
    back = parse_lattice(json.dumps(lattice.to_dict()))
    assert {p.duration_s for p in back.primitives} == {*DURATIONS_S, 1.0}
    # the short primitive of a gait reaches less far than its whole one
    first = [p for p in back.primitives if p.start_angle_index == 0 and p.gait_bin == 7]
    lengths = {p.duration_s: p.trajectory_length_m for p in first}
    assert lengths[0.24] < lengths[0.5] < lengths[1.0]
