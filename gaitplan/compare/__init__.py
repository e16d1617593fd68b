"""Optimizer comparison (thesis Fig. 5.1): methods × trials on one robot, QD metrics, plots."""

from __future__ import annotations

from gaitplan.compare.report import (
    mean_ci,
    plot,
    read_tidy_csv,
    summary_markdown,
    write_tidy_csv,
)
from gaitplan.compare.runner import (
    Pair,
    check_methods,
    make_pairs,
    read_series,
    run_experiment,
    write_outputs,
)

__all__ = [
    "Pair",
    "check_methods",
    "make_pairs",
    "mean_ci",
    "plot",
    "read_series",
    "run_experiment",
    "summary_markdown",
    "read_tidy_csv",
    "write_outputs",
    "write_tidy_csv",
]
