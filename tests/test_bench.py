"""The planning benchmark: isolated runs, Table 5.1 layout, an OMPL/Planner Arena database."""

from __future__ import annotations

import csv
import os
import signal
import sqlite3
import time

import pytest
from click.testing import CliRunner

from gaitplan.bench import make_jobs, run_jobs, run_planning_job
from gaitplan.cli import main
from gaitplan.errors import InputError

SCENARIOS = ["scenarios/free/goal3.yaml", "scenarios/free/goal1.yaml"]


@pytest.mark.slow
def test_small_benchmark_writes_table_csv_and_ompl_database(tmp_path):
    out = tmp_path / "bench"
    result = CliRunner().invoke(
        main,
        [
            "benchmark", *SCENARIOS,
            "--control-sets", "random-torque,libraries/snake7_boknn.json",
            "--planners", "astar-plain", "--runs", "1", "--time-limit", "20", "--workers", "2",
            "--out", str(out),
        ],
    )  # fmt: skip
    assert result.exit_code == 0, result.output
    rows = list(csv.DictReader((out / "results.csv").open()))
    assert len(rows) == 4
    by = {(r["scenario"], r["control_set"]): r for r in rows}
    for scenario in ("free-goal3", "free-goal1"):
        assert by[(scenario, "snake7_boknn")]["reached_goal"] == "True"
        assert by[(scenario, "random-torque")]["reached_goal"] == "False"  # as in the thesis
    table = (out / "table.md").read_text()
    assert "| control set | planner | free-goal1 | free-goal3 |" in table
    assert "| snake7_boknn | astar-plain | 100%" in table
    r = by[("free-goal1", "snake7_boknn")]  # the cell shows the physics a run paid for
    cell = f"100% · {r['nodes_expanded']} · {r['physics_propagations']} · "
    assert int(r["physics_propagations"]) > int(r["nodes_expanded"]) and cell in table
    assert "mean physics propagations" in table
    db = sqlite3.connect(out / "benchmark.db")
    assert db.execute("select count(*) from runs").fetchone()[0] == 4
    assert db.execute("select count(*) from experiments").fetchone()[0] == 2
    planners = {name for (name,) in db.execute("select name from plannerConfigs")}
    assert planners == {"astar-plain[random-torque]", "astar-plain[snake7_boknn]"}
    columns = {c[1] for c in db.execute("pragma table_info(runs)")}
    assert {"time", "solved", "graph_states", "path_duration"} <= columns


def _killed_in_run_1(job, out_dir):
    """A real planning run, except that run 1's process dies by SIGKILL mid-run."""
    if job.run == 1:
        os.kill(os.getpid(), signal.SIGKILL)
    return run_planning_job(job, out_dir)


def _hangs(job, out_dir):
    time.sleep(60)


def _raises(job, out_dir):
    raise ValueError("no such gait")


@pytest.mark.slow
def test_a_crashing_run_is_recorded_and_the_others_complete(tmp_path):
    jobs = make_jobs(SCENARIOS[:1], ["random-torque"], ["astar-plain"], 3, 5.0)
    records = run_jobs(jobs, tmp_path, workers=2, run_job=_killed_in_run_1)
    assert [r.job for r in records] == jobs
    assert not records[1].ok and records[1].failure == "exit code -9"
    assert records[0].ok and records[2].ok
    assert records[0].result.status in ("failed", "timeout")
    assert not (tmp_path / f"{jobs[1].key}.json").exists()
    assert (tmp_path / f"{jobs[0].key}.json").exists() and (
        tmp_path / f"{jobs[0].key}.rrd"
    ).exists()
    # re-running resumes: finished runs are read back, the crashed one runs again
    again = run_jobs(jobs, tmp_path, workers=2, run_job=_killed_in_run_1)
    assert [r.result for r in again] == [r.result for r in records]


@pytest.mark.slow
def test_a_hanging_run_is_killed_and_recorded(tmp_path):
    jobs = make_jobs(SCENARIOS[:1], ["random-cpg"], ["astar-plain"], 1, 0.5)
    (record,) = run_jobs(jobs, tmp_path, workers=1, grace_s=1.0, run_job=_hangs)
    assert not record.ok and record.failure.startswith("killed after 1.5 s")


@pytest.mark.slow
def test_an_error_in_a_run_is_recorded_with_its_message(tmp_path):
    jobs = make_jobs(SCENARIOS[:1], ["random-cpg"], ["astar-plain"], 1, 0.5)
    (record,) = run_jobs(jobs, tmp_path, workers=1, run_job=_raises)
    assert not record.ok and record.failure == "ValueError: no such gait"


def test_a_benchmark_world_replaces_every_scenario_world_and_names_the_runs(tmp_path):
    from gaitplan.worlds import load_world

    moon = load_world("moon")
    (tmp_path / "moon.yaml").write_text(
        open(SCENARIOS[0]).read().replace("../../libraries/", f"{os.getcwd()}/libraries/")
        + "world: moon\n"
    )
    (earth_job,) = make_jobs(SCENARIOS[:1], ["random-cpg"], ["astar-plain"], 1, 5.0)
    (moon_job,) = make_jobs(SCENARIOS[:1], ["random-cpg"], ["astar-plain"], 1, 5.0, moon)
    (own_job,) = make_jobs([str(tmp_path / "moon.yaml")], ["random-cpg"], ["astar-plain"], 1, 5.0)
    assert (
        earth_job.world.name == "earth"
        and earth_job.key == "free-goal3__random-cpg__astar-plain__run0"
    )
    assert moon_job.world == moon and moon_job.key == f"{earth_job.key}__world-{moon.world_hash()}"
    assert own_job.world == moon  # no --world: the scenario's own world: key
    # an Earth library in a Moon benchmark is refused before any run, naming --world
    with pytest.raises(InputError, match="learned in world earth .* but --world is moon"):
        make_jobs(SCENARIOS[:1], ["libraries/snake7_boknn.json"], ["astar"], 1, 5.0, moon)
    with pytest.raises(InputError, match="moon.yaml's world: is moon"):
        make_jobs([str(tmp_path / "moon.yaml")], ["libraries/snake7_boknn.json"], ["astar"], 1, 5.0)


@pytest.mark.slow
def test_benchmark_world_runs_in_that_world_and_the_csv_says_so(tmp_path):
    out = tmp_path / "bench"
    argv = ["benchmark", SCENARIOS[0], "--control-sets", "random-cpg", "--planners", "astar-plain",
            "--runs", "1", "--time-limit", "2", "--workers", "1", "--world", "mars", "--out", str(out)]  # fmt: skip
    result = CliRunner().invoke(main, argv)
    assert result.exit_code == 0, result.output
    (row,) = list(csv.DictReader((out / "results.csv").open()))
    assert row["world"] == "mars" and row["ok"] == "True", row
    assert len(list((out / "runs").glob("*__world-*.json"))) == 1
