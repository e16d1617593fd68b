"""gaitplan: learn libraries of rhythmic CPG gaits for hard-to-control robots and plan with them.

The public API, the same as the CLI's commands (each command is a few lines over one of these):

- robots: `load_robot` -> `RobotSpec`; worlds: `load_world` -> `World`
- gaits: `evaluate_gait`, `evaluate_gaits` -> `GaitOutcome` (velocity m/s, yaw rate °/s, bin,
  expected `Transition` per primitive); `sample` (the sparsity study)
- libraries: `build_library` (start/resume, progress callback, local or Ray executor) ->
  `BuildReport`; `load_library` -> `GaitLibrary` (`.save(path)`); `library_frame` (pandas);
  `add_switches` (the gait-switch table of library schema version 2); `export_lattice` (Nav2's
  state-lattice control set); `score_library` (a library's planning score on a suite)
- planning: `load_scenario` / `make_scenario` -> `Scenario`; `solve` -> `Solution` (plan, tree,
  `.result.executed`: the MuJoCo ground truth with its trajectory ``(n, 3)``);
  `write_recording` (Rerun .rrd)
- execution: `solve(..., execute=, disturb=, draws=)` closed-loop and in a disturbed world;
  `load_disturbance` -> `Disturbance`; `robustness` (the robustness benchmark)
- experiments: `compare_methods` (optimizer comparison), `benchmark` (planning benchmark)
- errors: `GaitplanError` and its children, each one line naming the file, key or argument.

Names load on first use, so ``import gaitplan`` stays fast; everything not in `__all__` is
private.
"""

from __future__ import annotations

import importlib

from gaitplan.errors import (
    GaitplanError,
    GaitplanWarning,
    InputError,
    LibraryFormatError,
    PlannerError,
    ScenarioError,
    SimulationError,
)

__version__ = "0.1.0"

_LAZY = {
    "add_short_primitives": "gaitplan.api",
    "add_switches": "gaitplan.api",
    "benchmark": "gaitplan.api",
    "build_library": "gaitplan.api",
    "compare_methods": "gaitplan.api",
    "evaluate_gait": "gaitplan.api",
    "evaluate_gaits": "gaitplan.api",
    "export_mprim": "gaitplan.api",
    "library_text": "gaitplan.api",
    "list_robots": "gaitplan.api",
    "view": "gaitplan.api",
    "export_lattice": "gaitplan.api",
    "library_frame": "gaitplan.api",
    "load_robot": "gaitplan.api",
    "make_scenario": "gaitplan.api",
    "robustness": "gaitplan.api",
    "load_disturbance": "gaitplan.plan.disturbance",
    "Disturbance": "gaitplan.plan.disturbance",
    "sample": "gaitplan.api",
    "score_library": "gaitplan.api",
    "solve": "gaitplan.api",
    "write_recording": "gaitplan.api",
    "load_library": "gaitplan.library.format",
    "load_scenario": "gaitplan.plan.scenario",
    "load_world": "gaitplan.worlds",
    "BuildReport": "gaitplan.learn.loop",
    "Execution": "gaitplan.plan.execute",
    "Gait": "gaitplan.library.format",
    "GaitLibrary": "gaitplan.library.format",
    "GaitOutcome": "gaitplan.evaluate.outcome",
    "PlanResult": "gaitplan.plan.result",
    "RobotSpec": "gaitplan.robots.spec",
    "Scenario": "gaitplan.plan.scenario",
    "Solution": "gaitplan.plan.solve",
    "Transition": "gaitplan.evaluate.outcome",
    "World": "gaitplan.worlds",
}

__all__ = [
    *sorted(_LAZY),
    "GaitplanError",
    "GaitplanWarning",
    "InputError",
    "LibraryFormatError",
    "PlannerError",
    "ScenarioError",
    "SimulationError",
    "__version__",
]


def __getattr__(name: str):
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'gaitplan' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
