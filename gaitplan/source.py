"""Identity of the code that produced a result: a hash over gaitplan's own source files.

`RobotSpec.model_hash` covers the robot (MJCF and outcome settings) but not the CPG, evaluator
or method code. A run store records this hash when it is created, and every later session that
adds evaluations with different code is recorded beside it, so a result made by more than one
version of gaitplan says so.
"""

from __future__ import annotations

import hashlib
from functools import cache
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent
SOURCE_SUFFIXES = (".py", ".xml")


@cache
def source_hash() -> str:
    """sha256 (16 hex digits) over the relative path and bytes of every package source file."""
    h = hashlib.sha256()
    files = sorted(p for p in PACKAGE_DIR.rglob("*") if p.suffix in SOURCE_SUFFIXES)
    for path in files:
        h.update(path.relative_to(PACKAGE_DIR).as_posix().encode())
        h.update(b"\0")
        h.update(path.read_bytes())
        h.update(b"\0")
    return h.hexdigest()[:16]
