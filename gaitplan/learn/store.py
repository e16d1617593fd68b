"""Run store: an SQLite database in the run directory, one row per finished evaluation.

Rows are committed one at a time (WAL journal), so a run killed at any moment — kill -9
included — keeps every evaluation that had finished, and `eval_index` is UNIQUE, so a resumed
run can neither lose nor repeat one. The `meta` table holds the run's settings as JSON.
"""

from __future__ import annotations

import json
import sqlite3
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gaitplan.errors import InputError
from gaitplan.evaluate.outcome import GaitOutcome, Transition

DB_NAME = "run.sqlite"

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

    def __init__(self, run_dir: Path, connection: sqlite3.Connection):
        self.run_dir = run_dir
        self._db = connection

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
        store = cls(run_dir, _connect(run_dir / DB_NAME))
        with store._db:
            store._db.executemany(
                "INSERT INTO meta (key, value) VALUES (?, ?)",
                [(k, json.dumps(v)) for k, v in meta.items()],
            )
        return store

    @classmethod
    def open(cls, run_dir: str | Path) -> RunStore:
        run_dir = Path(run_dir)
        if not (run_dir / DB_NAME).is_file():
            raise InputError(f"{run_dir}: no run to resume (no {DB_NAME} in it)")
        return cls(run_dir, _connect(run_dir / DB_NAME))

    def meta(self) -> dict:
        return {k: json.loads(v) for k, v in self._db.execute("SELECT key, value FROM meta")}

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
        return [
            EvaluationRecord(
                eval_index=r[0],
                node=r[1],
                worker=r[2],
                method=r[3],
                run_seed=r[4],
                outcome=outcome_from_dict(json.loads(r[6]), r[5], json.loads(r[7])),
                submitted_at=r[8],
                started_at=r[9],
                finished_at=r[10],
            )
            for r in rows
        ]

    def count(self) -> int:
        return self._db.execute("SELECT COUNT(*) FROM evaluations").fetchone()[0]

    def close(self) -> None:
        self._db.close()


def _connect(path: Path) -> sqlite3.Connection:
    db = sqlite3.connect(path)
    db.execute("PRAGMA journal_mode=WAL")
    db.execute("PRAGMA synchronous=NORMAL")
    db.executescript(SCHEMA)
    return db
