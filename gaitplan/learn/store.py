"""Run store: an SQLite database in the run directory, one row per finished evaluation.

Rows are committed one at a time (WAL journal), so a run killed at any moment — kill -9
included — keeps every evaluation that had finished, and `eval_index` is UNIQUE, so a resumed
run can neither lose nor repeat one. The `meta` table holds the run's settings as JSON.

A store holds an exclusive lock on ``RUN_DIR/run.lock`` while open (a second build on the same
directory gets one line naming the holder), and `open` checks the file is a run store with its
tables and settings before anything reads it; a damaged row is one line naming its index.
"""

from __future__ import annotations

import fcntl
import json
import math
import os
import socket
import sqlite3
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gaitplan.errors import InputError
from gaitplan.evaluate.outcome import GaitOutcome, Transition
from gaitplan.files import note_input, open_lock, refuse_link

DB_NAME = "run.sqlite"
LOCK_NAME = "run.lock"
REQUIRED_META = ("robot", "method", "budget", "seed", "out", "model_hash")

SCHEMA = """
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS evaluations (
    row INTEGER PRIMARY KEY AUTOINCREMENT,  -- completion order
    eval_index INTEGER NOT NULL UNIQUE,     -- position in the run's sequence of asks
    node INTEGER NOT NULL,
    worker TEXT NOT NULL,
    method TEXT NOT NULL,
    run_seed INTEGER NOT NULL,
    eval_seed INTEGER NOT NULL,
    params TEXT NOT NULL,                   -- JSON list, parameter units
    outcome TEXT NOT NULL,                  -- JSON, GaitOutcome.to_dict()
    forward_velocity_m_s REAL NOT NULL,
    yaw_rate_deg_s REAL NOT NULL,
    stable INTEGER NOT NULL,
    bin INTEGER,
    submitted_at REAL NOT NULL,             -- unix time, driver clock
    started_at REAL NOT NULL,               -- unix time, worker clock
    finished_at REAL NOT NULL
);
"""


@dataclass(frozen=True)
class EvaluationRecord:
    """One finished evaluation as stored."""

    eval_index: int
    node: int
    worker: str
    method: str
    run_seed: int
    outcome: GaitOutcome
    submitted_at: float
    started_at: float
    finished_at: float

    @property
    def params(self) -> np.ndarray:
        return np.array(self.outcome.params)


def outcome_from_dict(params, seed: int, d: dict) -> GaitOutcome:
    """Inverse of `GaitOutcome.to_dict` (which leaves out params and seed)."""
    return GaitOutcome(
        params=tuple(float(v) for v in params),
        seed=int(seed),
        forward_velocity_m_s=float(d["forward_velocity_m_s"]),
        yaw_rate_deg_s=float(d["yaw_rate_deg_s"]),
        yaw_rate_spread_deg_s=float(d["yaw_rate_spread_deg_s"]),
        stable=bool(d["stable"]),
        bin=None if d["bin"] is None else int(d["bin"]),
        diverged=bool(d["diverged"]),
        tipped=bool(d["tipped"]),
        transition=Transition.from_dict(d["transition"]),
    )


class RunStore:
    """The run directory's database. `create` for a new run, `open` to resume one."""

    def __init__(self, run_dir: Path, connection: sqlite3.Connection, lock_fd: int):
        self.run_dir = run_dir
        self._db = connection
        self._lock_fd = lock_fd

    @property
    def path(self) -> Path:
        return self.run_dir / DB_NAME

    @classmethod
    def create(cls, run_dir: str | Path, meta: dict) -> RunStore:
        run_dir = Path(run_dir)
        if (run_dir / DB_NAME).exists():
            raise InputError(
                f"run_dir {run_dir} already holds a run; resume it or choose another run_dir",
                parameter="run_dir",
            )
        run_dir.mkdir(parents=True, exist_ok=True)
        lock_fd = _lock(run_dir)
        store = cls(run_dir, _connect(run_dir / DB_NAME, create=True), lock_fd)
        with store._db:
            store._db.executemany(
                "INSERT INTO meta (key, value) VALUES (?, ?)",
                [(k, json.dumps(v)) for k, v in meta.items()],
            )
        return store

    @classmethod
    def open(cls, run_dir: str | Path, parameter: str = "run_dir") -> RunStore:
        """The store in `run_dir`, locked (`parameter`: what named it, for the lock's message)."""
        run_dir = Path(run_dir)
        if not (run_dir / DB_NAME).is_file():
            raise InputError(
                f"{parameter} {run_dir}: no run to resume (no {DB_NAME} in it)", parameter
            )
        lock_fd = _lock(run_dir, parameter)
        note_input(run_dir / DB_NAME)  # an input of the command too: no output replaces it
        try:
            store = cls(run_dir, _connect(run_dir / DB_NAME, create=False), lock_fd)
            missing = [k for k in REQUIRED_META if k not in store.meta()]
        except BaseException:
            os.close(lock_fd)
            raise
        if missing:
            store.close()
            raise InputError(
                f"{run_dir / DB_NAME}: not a complete run store (meta lacks {missing[0]})"
            )
        return store

    def meta(self) -> dict:
        try:
            return {k: json.loads(v) for k, v in self._db.execute("SELECT key, value FROM meta")}
        except (sqlite3.DatabaseError, ValueError) as exc:
            raise InputError(f"{self.path}: damaged run store meta ({exc})") from None

    def set_meta(self, key: str, value) -> None:
        with self._db:
            self._db.execute(
                "INSERT OR REPLACE INTO meta (key, value) VALUES (?, ?)", (key, json.dumps(value))
            )

    def append(self, record: EvaluationRecord) -> None:
        """Commit one finished evaluation (IntegrityError if its index is already stored)."""
        o = record.outcome
        with self._db:
            self._db.execute(
                "INSERT INTO evaluations (eval_index, node, worker, method, run_seed, eval_seed, "
                "params, outcome, forward_velocity_m_s, yaw_rate_deg_s, stable, bin, "
                "submitted_at, started_at, finished_at) "
                "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                (
                    record.eval_index,
                    record.node,
                    record.worker,
                    record.method,
                    record.run_seed,
                    o.seed,
                    json.dumps(list(o.params)),
                    json.dumps(o.to_dict(), allow_nan=False),
                    o.forward_velocity_m_s,
                    o.yaw_rate_deg_s,
                    int(o.stable),
                    o.bin,
                    record.submitted_at,
                    record.started_at,
                    record.finished_at,
                ),
            )

    def records(self) -> list[EvaluationRecord]:
        """Every stored evaluation, in completion order."""
        rows = self._db.execute(
            "SELECT eval_index, node, worker, method, run_seed, eval_seed, params, outcome, "
            "submitted_at, started_at, finished_at FROM evaluations ORDER BY row"
        )
        return [self._record(r) for r in rows]

    def _record(self, r: tuple) -> EvaluationRecord:
        try:
            params = json.loads(r[6])
            outcome = outcome_from_dict(params, r[5], json.loads(r[7]))
            numbers = [*outcome.params, outcome.forward_velocity_m_s, outcome.yaw_rate_deg_s]
            if not all(math.isfinite(v) for v in numbers):
                raise ValueError("a non-finite number")
        except (ValueError, TypeError, KeyError) as exc:
            raise InputError(f"{self.path}: evaluation {r[0]} is damaged ({exc})") from None
        return EvaluationRecord(
            eval_index=r[0],
            node=r[1],
            worker=r[2],
            method=r[3],
            run_seed=r[4],
            outcome=outcome,
            submitted_at=r[8],
            started_at=r[9],
            finished_at=r[10],
        )

    def count(self) -> int:
        return self._db.execute("SELECT COUNT(*) FROM evaluations").fetchone()[0]

    def close(self) -> None:
        self._db.close()
        if self._lock_fd >= 0:
            os.close(self._lock_fd)  # releases the lock
            self._lock_fd = -1


def _lock(run_dir: Path, parameter: str = "run_dir") -> int:
    """An exclusive lock on the run directory, or InputError naming the process that holds it
    (`parameter`: the argument that named the directory, run_dir or resume)."""
    fd = open_lock(run_dir / LOCK_NAME)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        holder = os.pread(fd, 200, 0).decode(errors="replace").strip() or "another process"
        os.close(fd)
        raise InputError(
            f"{parameter} {run_dir} is in use by {holder}; wait for it"
            + (" or use another run_dir" if parameter == "run_dir" else ""),
            parameter=parameter,
        ) from None
    os.ftruncate(fd, 0)
    os.pwrite(fd, f"process {os.getpid()} on {socket.gethostname()}\n".encode(), 0)
    return fd


def _connect(path: Path, create: bool) -> sqlite3.Connection:
    """The database, with its tables made (`create`) or checked (InputError if not a store)."""
    for member in (path, Path(f"{path}-wal"), Path(f"{path}-shm")):
        refuse_link(member)  # SQLite would write through a link
    try:
        db = sqlite3.connect(path)
        if not create:
            tables = {r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type='table'")}
            missing = sorted({"meta", "evaluations"} - tables)
            if missing:
                db.close()
                raise InputError(f"{path}: not a gaitplan run store (no {missing[0]} table)")
            columns = {r[1] for r in db.execute("PRAGMA table_info(evaluations)")}
            if not {"eval_index", "params", "outcome", "finished_at"} <= columns:
                db.close()
                raise InputError(f"{path}: not a gaitplan run store (evaluations lacks columns)")
        db.execute("PRAGMA journal_mode=WAL")
        db.execute("PRAGMA synchronous=NORMAL")
        if create:
            db.executescript(SCHEMA)
    except sqlite3.DatabaseError as exc:
        raise InputError(f"{path}: not a gaitplan run store ({exc})") from None
    return db
