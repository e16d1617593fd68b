"""Gait libraries: the versioned file format (loading validates, writing is atomic), the
gait-switch table (`gaitplan.library.switch`) and the builder's archive of every evaluated gait
(`gaitplan.library.archive`)."""

from __future__ import annotations

from gaitplan.library.archive import GaitArchive, load_archive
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
    "GaitArchive",
    "GaitLibrary",
    "Provenance",
    "SwitchTable",
    "library_from_dict",
    "load_archive",
    "load_library",
    "write_json_atomic",
]
