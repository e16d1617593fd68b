"""Gait evaluation: simulate a CPG gait in MuJoCo and measure its steady-state motion."""

from __future__ import annotations

from gaitplan.evaluate.evaluator import (
    Evaluator,
    EvaluatorFactory,
    StartMeasure,
    combine_starts,
    start_is_stable,
)
from gaitplan.evaluate.outcome import GaitOutcome, Transition
from gaitplan.evaluate.simulator import STATE_SPEC, RobotSimulator, RolloutResult, Trace

__all__ = [
    "STATE_SPEC",
    "Evaluator",
    "EvaluatorFactory",
    "GaitOutcome",
    "RobotSimulator",
    "RolloutResult",
    "StartMeasure",
    "Trace",
    "Transition",
    "combine_starts",
    "start_is_stable",
]
