"""The build loop on real MuJoCo evaluations: CLI, asynchronous workers, kill -9 and resume."""

from __future__ import annotations

import json
import os
import re
import shutil
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest
from click.testing import CliRunner

from gaitplan.cli import main
from gaitplan.learn import (
    BuildSettings,
    EvaluatorFactory,
    LocalExecutor,
    run_build,
    start_run,
)
from gaitplan.library import load_library
from gaitplan.source import source_hash

REPO = Path(__file__).resolve().parents[1]


def rows(run_dir: Path) -> list[tuple]:
    with sqlite3.connect(run_dir / "run.sqlite") as db:
        return db.execute(
            "SELECT eval_index, node, worker, started_at, finished_at FROM evaluations ORDER BY row"
        ).fetchall()


@pytest.mark.slow
@pytest.mark.parametrize("method", ["mc", "knn", "bo", "boknn"])
def test_cli_builds_a_valid_library(tmp_path, snake7, method):
    run_dir, out = tmp_path / "run", tmp_path / f"{method}.json"
    result = CliRunner().invoke(
        main,
        ["build-library", "--robot", "snake7", "--method", method, "--budget", "30"]
        + ["--no-switches"]  # the table: `test_cli_build_simulates_its_switch_table...`
        + [
            "--workers",
            "2",
            "--seed",
            "3",
            "--run-dir",
            str(run_dir),
            "--out",
            str(out),
            "--quiet",
        ],
    )
    assert result.exit_code == 0, result.output
    library = load_library(out, snake7)
    assert library.provenance.method == method and library.provenance.evaluations_used == 30
    assert library.provenance.source_hash == source_hash()  # the code that built it
    assert len(library.gaits) >= 3
    assert library.switch is None and library.schema_version == 1  # --no-switches
    assert "switch table took " not in result.output and "--no-switches skips" not in result.output
    for g in library.gaits:  # each bin's gait is the fastest stable evaluation that landed there
        assert snake7.bin_of(g.yaw_rate_deg_s) == g.bin
        assert g.forward_velocity_m_s >= snake7.stability.min_forward_velocity_m_s
    assert sorted(r[0] for r in rows(run_dir)) == list(range(30))
    series = (run_dir / "best_per_bin.csv").read_text().splitlines()
    assert series[0].split(",")[:3] == ["evaluations", "elapsed_s", "bin_0"]
    assert [line.split(",")[0] for line in series[1:]] == ["25"]
    shown = CliRunner().invoke(main, ["show", str(out)])
    assert shown.exit_code == 0 and f"{len(library.gaits)}/15 bins" in shown.output


@pytest.mark.slow
def test_cli_build_simulates_its_switch_table_and_says_what_it_cost(tmp_path, snake7):
    """A build without --no-switches: the library gains the gait-switch table (schema 3) and
    the build says what the table took (a small build: the table grows with gaits squared;
    what the table holds is tests/test_library_switch.py's)."""
    out = tmp_path / "mc.json"
    args = ["build-library", "--robot", "snake7", "--method", "mc", "--budget", "8",
            "--workers", "2", "--seed", "3", "--run-dir", str(tmp_path / "run"),
            "--out", str(out), "--quiet"]  # fmt: skip
    result = CliRunner().invoke(main, args)
    assert result.exit_code == 0, result.output
    library = load_library(out, snake7)
    assert len(library.gaits) >= 2 and library.provenance.evaluations_used == 8
    assert library.switch is not None and library.schema_version == 3
    assert "switch table took " in result.output and "--no-switches skips it" in result.output
    shown = CliRunner().invoke(main, ["show", str(out)])
    assert shown.exit_code == 0
    assert f"schema 3, switch table from {library.switch.n_simulated} primitives" in shown.output


@pytest.mark.slow
def test_asynchronous_scheduling_keeps_every_worker_busy(tmp_path, snake7):
    settings = BuildSettings("snake7", "boknn", 24, 0, str(tmp_path / "lib.json"))
    store = start_run(settings, tmp_path / "run")
    pool = LocalExecutor(EvaluatorFactory("snake7"), workers=2)
    try:
        report = run_build(store, pool)
    finally:
        pool.close()
        store.close()
    # whenever the loop waited, both workers had a job: nobody waits for a slower node
    assert report.in_flight_at_wait and set(report.in_flight_at_wait) == {2}
    done = rows(tmp_path / "run")
    workers = {r[2] for r in done}
    assert len(workers) == 2
    # each worker's jobs ran back to back: the gaps are small next to a job's duration
    for w in workers:
        mine = sorted((r[3], r[4]) for r in done if r[2] == w)
        durations = [f - s for s, f in mine]
        gaps = [mine[i + 1][0] - mine[i][1] for i in range(len(mine) - 1)]
        assert max(gaps) < 0.5 * min(durations) + 0.05, (gaps, durations)
    # the two workers ran concurrently (their busy periods overlap almost entirely)
    spans = [
        (min(r[3] for r in done if r[2] == w), max(r[4] for r in done if r[2] == w))
        for w in workers
    ]
    overlap = min(s[1] for s in spans) - max(s[0] for s in spans)
    assert overlap > 0.8 * min(s[1] - s[0] for s in spans)


def stored_count(run_dir: Path) -> int:
    """Rows stored so far by a running build (0 while its database is still being created)."""
    try:
        return len(rows(run_dir)) if (run_dir / "run.sqlite").exists() else 0
    except sqlite3.OperationalError:
        return 0


def build_cmd(*args: str) -> list[str]:
    return [sys.executable, "-m", "gaitplan.cli", "build-library", "--quiet", *args]


KILL_BUDGET, KILL_SEED = 20, 5  # the killed builds' settings, and the uninterrupted run's
# the kill tests and the uninterrupted build they compare with: one worker, one straight build
KILL_GROUP = pytest.mark.xdist_group("boknn-kills")


@pytest.fixture(scope="module")
def straight_boknn(tmp_path_factory):
    """An uninterrupted BOkNN build on one worker (KILL_BUDGET evaluations, KILL_SEED): the
    library a killed and resumed build of the same settings must give."""
    from gaitplan.learn import BuildSession

    run_dir = tmp_path_factory.mktemp("straight") / "run"
    with BuildSession.start(
        "snake7", "boknn", KILL_BUDGET, seed=KILL_SEED, run_dir=run_dir, workers=1
    ) as session:
        library = session.run().library
    assert len(library.gaits) >= 2  # a library to tell a wrong resume from
    return library


@pytest.mark.slow
@KILL_GROUP
def test_kill_9_then_resume_loses_and_repeats_nothing(tmp_path, snake7, straight_boknn):
    """The driver process killed by SIGKILL; `--resume` in a new process (the QD methods'
    resume is `test_an_interrupted_qd_run_resumes_into_the_run_compare_made`, in-process)."""
    budget = KILL_BUDGET
    env = dict(os.environ, PYTHONPATH=str(REPO))
    run_dir = tmp_path / "killed"
    args = ["--method", "boknn", "--budget", str(budget), "--workers", "1"]
    args += ["--seed", str(KILL_SEED), "--no-switches"]  # the gaits: what a resume reproduces
    proc = subprocess.Popen(
        build_cmd(*args, "--run-dir", str(run_dir), "--out", str(tmp_path / "killed.json")),
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
    )
    deadline = time.time() + 120
    while time.time() < deadline and proc.poll() is None:
        if stored_count(run_dir) >= 10:
            break
        time.sleep(0.05)
    assert proc.poll() is None, proc.stderr.read().decode()
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    n_before = len(rows(run_dir))
    assert 10 <= n_before < budget
    assert not (tmp_path / "killed.json").exists()

    resumed = subprocess.run(
        build_cmd("--resume", str(run_dir), "--no-switches"),
        env=env,
        capture_output=True,
        text=True,
    )
    assert resumed.returncode == 0, resumed.stderr
    assert f"({n_before} replayed)" in resumed.stdout
    assert "on 1 workers" in resumed.stdout  # a resumed run keeps its worker count
    indices = [r[0] for r in rows(run_dir)]
    assert len(indices) == budget and sorted(indices) == list(range(budget))
    # the same seed and budget without interruption gives the same library
    killed = load_library(tmp_path / "killed.json")
    assert killed.gaits == straight_boknn.gaits
    assert killed.provenance.evaluations_used == budget


@pytest.mark.slow
def test_resume_refuses_mismatched_settings_and_finished_store_is_a_noop(tmp_path, snake7):
    run_dir = tmp_path / "run"
    first = CliRunner().invoke(
        main,
        ["build-library", "--method", "mc", "--budget", "4", "--workers", "1"]
        + ["--run-dir", str(run_dir), "--quiet", "--no-switches"],  # about the store alone
    )
    assert first.exit_code == 0, first.output
    again = CliRunner().invoke(
        main, ["build-library", "--resume", str(run_dir), "--quiet", "--no-switches"]
    )
    assert again.exit_code == 0 and "(4 replayed)" in again.output
    assert len(rows(run_dir)) == 4
    clash = CliRunner().invoke(
        main, ["build-library", "--resume", str(run_dir), "--method", "bo", "--quiet"]
    )
    assert clash.exit_code == 1
    assert clash.output.strip() == "error: --method bo differs from the resumed run's mc"
    fallen = CliRunner().invoke(main, ["build-library", "--resume", str(run_dir), "--budget", "3"])
    assert fallen.exit_code == 1  # the session's one budget rule: keep or raise, never lower
    assert fallen.output.strip() == (
        f"error: --budget 3 is below the 4 of the run in {run_dir}; "
        "a resumed run can keep or raise its budget, not lower it"
    )
    assert len(rows(run_dir)) == 4
    taken = CliRunner().invoke(
        main, ["build-library", "--method", "mc", "--budget", "4", "--run-dir", str(run_dir)]
    )
    assert taken.exit_code == 1 and "already holds a run" in taken.output


def test_a_copied_run_writes_its_library_into_itself_not_over_the_original(tmp_path, snake7):
    """Resuming a copy of a run directory (to extend it) never replaces the library the
    original run wrote outside its folder: the copy writes RUN_DIR/library.json."""
    run_dir, out = tmp_path / "run", tmp_path / "library.json"
    build = ["build-library", "--method", "mc", "--workers", "1", "--quiet", "--no-switches"]
    first = CliRunner().invoke(
        main, build + ["--budget", "4", "--run-dir", str(run_dir), "--out", str(out)]
    )
    assert first.exit_code == 0, first.output
    original = out.read_bytes()
    shutil.copytree(run_dir, tmp_path / "copy", ignore=shutil.ignore_patterns("run.lock"))
    more = CliRunner().invoke(
        main,
        ["build-library", "--resume", str(tmp_path / "copy"), "--budget", "6", "--quiet"]
        + ["--no-switches"],
    )
    assert more.exit_code == 0, more.output
    assert out.read_bytes() == original
    extended = json.loads((tmp_path / "copy" / "library.json").read_text())
    assert extended["provenance"]["evaluations_used"] == 6
    assert f"wrote {tmp_path / 'copy' / 'library.json'}" in more.output


@pytest.mark.slow
def test_a_store_records_when_other_code_continues_it(tmp_path, snake7):
    run_dir = tmp_path / "run"
    build = ["build-library", "--method", "mc", "--workers", "1", "--quiet", "--no-switches"]
    first = CliRunner().invoke(main, build + ["--budget", "4", "--run-dir", str(run_dir)])
    assert first.exit_code == 0, first.output
    assert "warning" not in first.output

    def meta(key):
        with sqlite3.connect(run_dir / "run.sqlite") as db:
            return json.loads(
                db.execute("SELECT value FROM meta WHERE key = ?", (key,)).fetchone()[0]
            )

    assert meta("code_hash") == source_hash() and meta("code_changes") == []
    with sqlite3.connect(run_dir / "run.sqlite") as db:  # as if an older gaitplan made them
        db.execute("UPDATE meta SET value = ? WHERE key = 'code_hash'", ('"0123456789abcdef"',))
    resume = ["build-library", "--resume", str(run_dir), "--quiet", "--no-switches", "--budget"]
    extended = CliRunner().invoke(main, resume + ["6"])
    assert extended.exit_code == 0, extended.output
    assert (
        f"warning: {run_dir}: continuing from evaluation 4 with other gaitplan code than made "
        f"the stored evaluations (0123456789abcdef, now {source_hash()})"
    ) in extended.output
    assert meta("code_changes") == [{"code_hash": source_hash(), "from_evaluation": 4}]
    for budget in ("8", "8"):  # same code again, then a finished store: nothing more to note
        again = CliRunner().invoke(main, resume + [budget])
        assert again.exit_code == 0 and "warning" not in again.output
    assert len(meta("code_changes")) == 1


@pytest.mark.parametrize(
    "args, message",
    [
        (["build-library", "--method", "mc", "--budget", "0"], "--budget must be an integer in [1, 10000000], got 0"),
        (["build-library", "--method", "mc", "--budget", "4", "--seed", "-1"], "--seed must be an integer in [0, 9223372036854775807], got -1"),
        (["build-library", "--method", "nope", "--budget", "4"], "--method 'nope' is unknown; expected one of mc, knn, bo, boknn, boknn-transfer, map-elites, cma-mae, bop-elites, gp-elites"),
        (["build-library", "--method", "mc", "--budget", "4", "--workers", "0"], "--workers must be an integer in [1, 1024], got 0"),
        (["build-library", "--method", "mc", "--budget", "4", "--address", "x:1"], "--address only applies to the ray executor"),
        (["sample", "--robot", "snake7", "-n", "0", "--out", "unused"], "-n must be an integer in [1, 10000000], got 0"),
        (["sample", "--robot", "snake7", "-n", "4", "--workers", "0", "--out", "unused"], "--workers must be an integer in [1, 1024], got 0"),
        (["compare", "--methods", "mc,mc", "--budget", "25", "--out", "unused"], "--methods names an item twice: 'mc,mc'"),
    ],
)  # fmt: skip
def test_library_errors_name_the_flag_of_their_parameter(tmp_path, monkeypatch, args, message):
    monkeypatch.chdir(tmp_path)  # nothing may be created before the arguments are checked
    result = CliRunner().invoke(main, args)
    assert result.exit_code == 1
    assert result.output.strip().splitlines()[-1] == f"error: {message}"  # after any bar
    assert result.output.count("error") == 1
    assert list(tmp_path.iterdir()) == []


@pytest.fixture(scope="module")
def built_library_text():
    """A library a build wrote (the shipped MC one: `show` of a fresh build is checked in
    `test_cli_builds_a_valid_library`)."""
    path = REPO / "libraries" / "snake7_mc.json"
    assert load_library(path).gaits
    return path.read_text()


@pytest.mark.parametrize(
    "corrupt, fragment",
    [
        (lambda text: text[: len(text) // 2], "not valid JSON"),
        (lambda text: _set(text, "schema_version", 7), "schema_version must be 1"),
        (lambda text: _set(text, "model_hash", "feedfacefeedface"), "model_hash feedfacefeedface"),
        (
            lambda text: re.sub(
                r'"forward_velocity_m_s": [-0-9.e]+', '"forward_velocity_m_s": NaN', text, count=1
            ),
            "NaN is not a number JSON allows",
        ),
    ],
)
@pytest.mark.slow
def test_show_rejects_a_damaged_library_in_one_line(
    tmp_path, built_library_text, corrupt, fragment
):
    out = tmp_path / "lib.json"
    out.write_text(corrupt(built_library_text))
    result = CliRunner().invoke(main, ["show", str(out)])
    assert result.exit_code == 1
    message = result.output.strip()
    assert message.startswith("error: ") and "\n" not in message and fragment in message


def _set(text: str, key: str, value) -> str:
    d = json.loads(text)
    d[key] = value
    return json.dumps(d)


@pytest.mark.slow
@KILL_GROUP
def test_a_worker_killed_mid_build_is_replaced_and_nothing_is_lost_or_repeated(
    tmp_path, snake7, straight_boknn
):
    """kill -9 of a worker (not the driver): its job is queued again on a fresh worker."""
    from gaitplan.learn import BuildSession

    killed = []
    with BuildSession.start(
        "snake7", "boknn", KILL_BUDGET, seed=KILL_SEED, run_dir=tmp_path / "killed", workers=1
    ) as session:

        def progress(done, rate, best):
            if done >= 6 and not killed:
                pid = int(session.store.records()[-1].worker.rpartition(":")[2])
                os.kill(pid, signal.SIGKILL)  # the worker is busy with the next job now
                killed.append(pid)

        report = session.run(progress)
    assert killed
    stored = rows(tmp_path / "killed")
    assert sorted(r[0] for r in stored) == list(range(KILL_BUDGET))  # every evaluation once
    workers = [r[2] for r in stored]
    assert len(set(workers)) == 2 and workers.index(workers[-1]) == 6  # a new worker redid job 6
    assert report.library.gaits == straight_boknn.gaits  # one worker: the same asks, same gaits
