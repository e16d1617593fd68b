"""Library building (thesis ch. 4): the methods of `METHODS` (each in its module with its own
options, collected by `gaitplan.learn.registry`) as ask/tell optimisers, an asynchronous loop
over W workers, N + 1 publish channels, an SQLite run store that survives kill -9, and the
`BuildSession` that starts, resumes and extends a run."""

from __future__ import annotations

from gaitplan.evaluate.evaluator import EvaluatorFactory  # the pool setup of a build
from gaitplan.learn.acquisition import upper_confidence_bound
from gaitplan.learn.best import BestPerBin
from gaitplan.learn.candidates import mixture_proposal, rejection_sample, uniform_candidates
from gaitplan.learn.channels import Channels
from gaitplan.learn.executors import (
    Executor,
    Finished,
    Job,
    LocalExecutor,
    RayExecutor,
    make_executor,
)
from gaitplan.learn.loop import (
    BuildReport,
    BuildSettings,
    ask_rng,
    evaluation_seed,
    resume_settings,
    run_build,
    start_run,
)
from gaitplan.learn.methods import (
    BayesOpt,
    BOkNN,
    BOkNNOptions,
    BONode,
    BOOptions,
    KNNBiased,
    KNNOptions,
    MonteCarlo,
)
from gaitplan.learn.optimizer import MethodOptions, Optimizer
from gaitplan.learn.registry import (
    METHODS,
    check_method,
    get_method,
    make_method,
    method_options,
    register_method,
)
from gaitplan.learn.session import BuildSession
from gaitplan.learn.space import UnitBox
from gaitplan.learn.store import EvaluationRecord, RunStore
from gaitplan.learn.surrogates import BinClassifier, GPSurrogate, rbf_kernel

__all__ = [
    "METHODS",
    "BONode",
    "BOOptions",
    "BOkNN",
    "BOkNNOptions",
    "BayesOpt",
    "BestPerBin",
    "BinClassifier",
    "BuildReport",
    "BuildSession",
    "BuildSettings",
    "Channels",
    "EvaluationRecord",
    "EvaluatorFactory",
    "Executor",
    "Finished",
    "GPSurrogate",
    "Job",
    "KNNBiased",
    "KNNOptions",
    "LocalExecutor",
    "MethodOptions",
    "MonteCarlo",
    "RayExecutor",
    "RunStore",
    "Optimizer",
    "UnitBox",
    "ask_rng",
    "check_method",
    "evaluation_seed",
    "get_method",
    "make_executor",
    "make_method",
    "method_options",
    "mixture_proposal",
    "rbf_kernel",
    "register_method",
    "rejection_sample",
    "resume_settings",
    "run_build",
    "start_run",
    "uniform_candidates",
    "upper_confidence_bound",
]
