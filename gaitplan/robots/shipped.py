"""Robot files shipped in gaitplan's checkout, found by name: ``scenarios/<dir>/robot.yaml``.

A shipped robot (the Ant, ``scenarios/ant/robot.yaml``) is an ordinary robot file; this module
only maps its ``name:`` to its path, so ``--robot ant`` and a library naming ``ant`` find it
without the path. Only each file's ``name:`` is read here; `get_robot` reads the whole file
when the name is asked for.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

import yaml

SHIPPED_GLOB = "scenarios/*/robot.yaml"
CHECKOUT = Path(__file__).resolve().parents[2]  # the directory holding gaitplan/ and scenarios/
POINT_AT_FILE = "or point at a robot file (--robot path/to/robot.yaml)"


@cache
def shipped_robot_files() -> dict[str, Path]:
    """Name -> path of every robot file matching `SHIPPED_GLOB` under the checkout, sorted by
    path; a file without a readable string ``name:`` is left out (reading it reports why)."""
    found: dict[str, Path] = {}
    for path in sorted(CHECKOUT.glob(SHIPPED_GLOB)):
        try:
            name = yaml.safe_load(path.read_text()).get("name")
        except (OSError, yaml.YAMLError, AttributeError):
            continue
        if isinstance(name, str) and name not in found:
            found[name] = path
    return found


def shipped_path(name: str) -> Path | None:
    """The shipped robot file named `name`, or None."""
    return shipped_robot_files().get(name)
