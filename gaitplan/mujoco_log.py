"""MuJoCo's warnings, kept off the terminal and out of the working directory.

By default MuJoCo prints ``WARNING: …`` to stdout and appends it to ``MUJOCO_LOG.TXT`` in the
working directory (a diverging gait, a questionable MJCF). gaitplan reports what matters itself:
a rollout that blows up is a "diverged" outcome, an MJCF that does not compile an InputError. So
every process that simulates routes MuJoCo's warnings here, where the last one is kept for a
debugger (`last_warning`) and nothing is written.
"""

from __future__ import annotations

import mujoco

__all__ = ["last_warning", "quiet_mujoco"]

_last: list[str] = []


def _keep(message: str) -> None:
    _last[:] = [message]


def quiet_mujoco() -> None:
    """Route MuJoCo's warnings to `last_warning` (idempotent; per process)."""
    if mujoco.get_mju_user_warning() is not _keep:
        mujoco.set_mju_user_warning(_keep)


def last_warning() -> str | None:
    """The last warning MuJoCo gave in this process, or None."""
    return _last[0] if _last else None
