"""Gait libraries: the versioned file format (loading validates, writing is atomic) and the
gait-switch table (`gaitplan.library.switch`)."""

from __future__ import annotations

from gaitplan.library.format import (
    READ_VERSIONS,
    SCHEMA_VERSION,
    Gait,
    GaitLibrary,
    Provenance,
    SwitchTable,
    library_from_dict,
    load_library,
    write_json_atomic,
)

__all__ = [
    "READ_VERSIONS",
    "SCHEMA_VERSION",
    "Gait",
    "GaitLibrary",
    "Provenance",
    "SwitchTable",
    "library_from_dict",
    "load_library",
    "write_json_atomic",
]
