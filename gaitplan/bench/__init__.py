"""Planning benchmark (thesis Table 5.1): control sets × planners × scenarios, isolated runs."""

from __future__ import annotations

from gaitplan.bench.jobs import Job, RunRecord, make_jobs, run_in_subprocess, run_jobs
from gaitplan.bench.report import markdown_table, ompl_database, ompl_logs, write_csv

__all__ = [
    "Job",
    "RunRecord",
    "make_jobs",
    "markdown_table",
    "ompl_database",
    "ompl_logs",
    "run_in_subprocess",
    "run_jobs",
    "write_csv",
]
