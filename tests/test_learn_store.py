"""Run stores at the door: one build per run directory (a lock naming its holder), and a damaged
store — not SQLite, truncated, empty, missing tables or settings, a bad row — is one line, exit 1."""

from __future__ import annotations

import os
import shutil
import socket
import sqlite3

import pytest
from click.testing import CliRunner

from gaitplan.cli import main
from gaitplan.errors import InputError
from gaitplan.learn import BuildSession
from gaitplan.learn.store import DB_NAME, RunStore

pytestmark = pytest.mark.slow  # each case resumes a real (tiny) build


@pytest.fixture(scope="module")
def finished_run(tmp_path_factory):
    run_dir = tmp_path_factory.mktemp("store") / "run"
    result = CliRunner().invoke(
        main,
        ["build-library", "--method", "mc", "--budget", "3", "--workers", "1", "--run-dir", str(run_dir), "--quiet", "--no-switches"],
    )  # fmt: skip
    assert result.exit_code == 0, result.output
    return run_dir


def _resume(run_dir, budget="3"):
    result = CliRunner().invoke(
        main, ["build-library", "--resume", str(run_dir), "--budget", budget, "--no-switches"]
    )
    lines = result.stderr.strip().splitlines()
    return result.exit_code, lines


def test_a_second_build_on_a_run_directory_is_refused_naming_the_holder(finished_run, tmp_path):
    run_dir = tmp_path / "run"
    shutil.copytree(finished_run, run_dir)
    with BuildSession.resume(run_dir, workers=1):
        code, lines = _resume(run_dir)
        assert code == 1 and len(lines) == 1
        assert f"is in use by process {os.getpid()} on {socket.gethostname()}" in lines[0]
        assert lines[0].startswith(f"error: --resume {run_dir}")  # the flag that named it
    code, lines = _resume(run_dir)  # the lock went with the session
    assert code == 0, lines


def _damage(run_dir, how):
    db = run_dir / DB_NAME
    if how == "not-sqlite":
        db.write_bytes(b"this is not a database" * 100)
    elif how == "truncated":
        db.write_bytes(db.read_bytes()[:100])
    elif how == "empty":
        db.write_bytes(b"")
    else:
        con = sqlite3.connect(db)
        with con:
            if how == "no-evaluations-table":
                con.execute("DROP TABLE evaluations")
            elif how == "no-robot-in-meta":
                con.execute("DELETE FROM meta WHERE key = 'robot'")
            elif how == "nan-row":
                con.execute("UPDATE evaluations SET params = '[NaN, 1, 1, 1, 1, 1, 1, 1, 1]'")
            elif how == "short-row":
                con.execute("UPDATE evaluations SET outcome = '{}' WHERE eval_index = 1")
        con.execute("PRAGMA wal_checkpoint(TRUNCATE)")
        con.close()


@pytest.mark.parametrize(
    "how, fragment",
    [
        ("not-sqlite", "not a gaitplan run store"),
        ("truncated", "not a gaitplan run store"),
        ("empty", "not a gaitplan run store"),
        ("no-evaluations-table", "no evaluations table"),
        ("no-robot-in-meta", "meta lacks robot"),
        ("nan-row", "is damaged (a non-finite number)"),
        ("short-row", "evaluation 1 is damaged"),
    ],
)
def test_a_damaged_store_is_one_line_and_exit_1(finished_run, tmp_path, how, fragment):
    run_dir = tmp_path / "run"
    shutil.copytree(finished_run, run_dir)
    _damage(run_dir, how)
    before = (run_dir / DB_NAME).read_bytes()
    code, lines = _resume(run_dir, budget="4")
    assert code == 1 and len(lines) == 1 and fragment in lines[0], lines
    assert (run_dir / DB_NAME).read_bytes() == before  # refused, not repaired or rewritten
    with pytest.raises(InputError, match=fragment.split(" (")[0]):
        store = RunStore.open(run_dir)
        store.records()
