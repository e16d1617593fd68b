"""Visual debugging: Rerun recordings of solves."""

from __future__ import annotations

from gaitplan.viz.recording import blueprint, view, write_recording

__all__ = ["blueprint", "view", "write_recording"]
