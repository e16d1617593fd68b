"""Read a saved .rrd back (tests, top-down renders): per entity, its rows and component values."""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

import rerun.chunk as rc


@dataclass
class EntityData:
    timelines: set[str] = field(default_factory=set)
    rows: int = 0
    components: dict[str, list] = field(default_factory=lambda: defaultdict(list))
    index: dict[str, list] = field(default_factory=lambda: defaultdict(list))


def read_recording(path: str | Path) -> dict[str, EntityData]:
    """Entity path -> rows, timelines and component values (as Python lists), from the file."""
    out: dict[str, EntityData] = defaultdict(EntityData)
    for chunk in rc.RrdReader(str(path)).stream():
        entity = out[chunk.entity_path]
        entity.rows += chunk.num_rows
        entity.timelines.update(chunk.timeline_names)
        batch = chunk.to_record_batch()
        for name in batch.schema.names:
            column = batch.column(name)
            if ":" in name:
                entity.components[name].extend(column.to_pylist())
            elif name in chunk.timeline_names and name != "log_time":
                entity.index[name].extend(column.cast("int64").to_pylist())
    return dict(out)
