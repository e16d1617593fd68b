"""Gait libraries: the versioned file format (loading validates, writing is atomic)."""

from __future__ import annotations

from gaitplan.library.format import (
    SCHEMA_VERSION,
    Gait,
    GaitLibrary,
    Provenance,
    library_from_dict,
    load_library,
    write_json_atomic,
)

__all__ = [
    "SCHEMA_VERSION",
    "Gait",
    "GaitLibrary",
    "Provenance",
    "library_from_dict",
    "load_library",
    "write_json_atomic",
]
