"""MuJoCo's warnings go to the `gaitplan.mujoco` logger, never to MUJOCO_LOG.TXT.

Left alone, MuJoCo prints each runtime warning (an unstable simulation, a full contact buffer)
to stdout and appends it to MUJOCO_LOG.TXT in the working directory. gaitplan detects what those
warnings mean itself (a diverged rollout is `Trace.diverged`), so they are logged at INFO:
`logging.getLogger("gaitplan.mujoco").setLevel(logging.INFO)` with a handler shows them.
Installed once, when gaitplan's robot code is imported (in every worker process too).
"""

from __future__ import annotations

import logging

import mujoco

LOGGER = logging.getLogger("gaitplan.mujoco")


def _warning(message: str) -> None:
    LOGGER.info("MuJoCo warning: %s", " ".join(str(message).split()))


def install() -> None:
    """Route MuJoCo's warnings to `LOGGER` (idempotent)."""
    mujoco.set_mju_user_warning(_warning)


install()
