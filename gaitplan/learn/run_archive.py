"""A run's archive: every evaluation in its store as a `GaitArchive` (the library keeps one per
bin; the archive keeps them all, for an adapter to choose among after damage)."""

from __future__ import annotations

from gaitplan.learn.loop import resume_settings
from gaitplan.learn.store import RunStore
from gaitplan.library.archive import GaitArchive
from gaitplan.library.format import Provenance
from gaitplan.robots import get_robot


def run_archive(store: RunStore) -> GaitArchive:
    """Every stored evaluation of the run in `store`, in completion order (the order its library
    was chosen in), with the run's settings as provenance; the code hash is that of the code
    that made the last stored evaluations."""
    settings = resume_settings(store)
    meta = store.meta()
    records = store.records()
    changes = meta.get("code_changes") or [{"code_hash": meta.get("code_hash")}]
    provenance = Provenance(
        method=settings.method,
        seed=settings.seed,
        budget=settings.budget,
        evaluations_used=len(records),
        wall_time_s=round(float(meta.get("elapsed_s", 0.0)), 3),
        gaitplan_version=str(meta.get("gaitplan_version", "unknown")),
        source_hash=changes[-1]["code_hash"],
    )
    return GaitArchive.for_robot(
        get_robot(settings.robot),
        [r.eval_index for r in records],
        [r.outcome for r in records],
        provenance,
        settings.world.record(),
    )
