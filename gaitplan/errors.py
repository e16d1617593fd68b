"""Exception hierarchy: one root, a few children; messages name the file/key and what was expected."""

from __future__ import annotations

__all__ = [
    "GaitplanError",
    "InputError",
    "LibraryFormatError",
    "PlannerError",
    "ScenarioError",
    "SimulationError",
    "GaitplanWarning",
]


class GaitplanError(Exception):
    """Root of every error gaitplan raises on purpose; the CLI prints it as one line, exit 1."""


class InputError(GaitplanError):
    """A bad argument, parameter name or value given by the user.

    `parameter` names the argument at fault in the library's own terms (``budget``, ``run_dir``);
    the message is written in those terms too (``budget must be >= 1, got 0``), and the CLI
    renders the parameter as its flag (``--budget must be >= 1, got 0``).
    """

    def __init__(self, message: str, parameter: str | None = None):
        super().__init__(message)
        self.parameter = parameter


class ScenarioError(GaitplanError):
    """A scenario file that is missing, malformed or describes an impossible problem."""


class LibraryFormatError(GaitplanError):
    """A gait-library file that is malformed, of another schema version or another robot model."""


class SimulationError(GaitplanError):
    """MuJoCo could not be set up (divergence during a rollout is an outcome, not this error)."""


class PlannerError(InputError):
    """A planner was misconfigured (failing to find a path is a status, not this error)."""


class GaitplanWarning(UserWarning):
    """Something a user should know that does not stop the command (the CLI prints one line)."""
