"""gaitplan: learn libraries of rhythmic CPG gaits for hard-to-control robots and plan with them."""

from __future__ import annotations

from gaitplan.errors import (
    GaitplanError,
    InputError,
    LibraryFormatError,
    PlannerError,
    ScenarioError,
    SimulationError,
)

__version__ = "0.1.0"

__all__ = [
    "GaitplanError",
    "InputError",
    "LibraryFormatError",
    "PlannerError",
    "ScenarioError",
    "SimulationError",
    "__version__",
]
