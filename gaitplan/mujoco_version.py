"""The MuJoCo versions gaitplan's committed libraries and numbers hold for, checked once per
process when the first robot is looked up (not at ``import gaitplan``, which stays cheap).

The libraries in `libraries/` and the numbers in `tools/experiments/` were made with MuJoCo
4.0.1 and 4.1.0; `tools/experiments/mujoco_versions` re-evaluates every gait of the shipped
boknn libraries under 4.0.1, 4.1.0 and 4.2.0 and finds 4.1.0 and 4.2.0 identical to the last
bit. `pyproject.toml` caps mujoco below 4.3; a version not listed here gets one warning.
"""

from __future__ import annotations

import warnings
from functools import cache

from gaitplan.errors import GaitplanWarning

KNOWN_MUJOCO_VERSIONS = ("4.0.1", "4.1.0", "4.2.0")


def mujoco_version_warning(version: str) -> str | None:
    """The warning for MuJoCo `version`, or None when it is one the numbers hold for."""
    if version in KNOWN_MUJOCO_VERSIONS:
        return None
    return (
        f"MuJoCo {version} is not one the shipped libraries and numbers were checked with "
        f"({', '.join(KNOWN_MUJOCO_VERSIONS)}); simulated motions may differ from them "
        f"(pip install 'mujoco=={KNOWN_MUJOCO_VERSIONS[-1]}')"
    )


@cache
def check_mujoco_version() -> str | None:
    """Warn (a `GaitplanWarning`, once per process) if the installed MuJoCo is not known."""
    import mujoco

    message = mujoco_version_warning(mujoco.__version__)
    if message is not None:
        warnings.warn(message, GaitplanWarning, stacklevel=3)
    return message
