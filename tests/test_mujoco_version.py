"""The installed MuJoCo is one the shipped numbers hold for; any other gets one warning."""

from __future__ import annotations

import mujoco

from gaitplan.mujoco_version import KNOWN_MUJOCO_VERSIONS, mujoco_version_warning


def test_installed_mujoco_is_a_known_version():
    assert mujoco.__version__ in KNOWN_MUJOCO_VERSIONS
    assert mujoco_version_warning(mujoco.__version__) is None


def test_an_unknown_version_names_itself_and_the_known_ones():
    message = mujoco_version_warning("4.3.0")
    assert message is not None and "MuJoCo 4.3.0" in message
    assert all(v in message for v in KNOWN_MUJOCO_VERSIONS)
