"""Planning benchmark (thesis Table 5.1): control sets × planners × scenarios, isolated runs."""

from __future__ import annotations

from gaitplan.bench.jobs import (
    Job,
    JobResult,
    RunRecord,
    make_jobs,
    run_in_child,
    run_jobs,
    run_planning_job,
)
from gaitplan.bench.report import (
    markdown_table,
    ompl_database,
    ompl_logs,
    write_csv,
    write_outputs,
)

__all__ = [
    "Job",
    "JobResult",
    "RunRecord",
    "make_jobs",
    "markdown_table",
    "ompl_database",
    "ompl_logs",
    "run_in_child",
    "run_jobs",
    "run_planning_job",
    "write_csv",
    "write_outputs",
]
