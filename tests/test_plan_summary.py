"""The solve summary's recording path keeps one recording per (scenario, planner, library)."""

from __future__ import annotations

from pathlib import Path

from gaitplan.plan.summary import default_recording_path, recording_text


def test_default_recording_path_names_an_overriding_library():
    assert default_recording_path("goal8", "astar", None) == Path("runs/goal8/astar.rrd")
    other = default_recording_path("goal8", "astar", "libraries/snake7_mc.json")
    assert other == Path("runs/goal8/astar-snake7_mc.rrd")


def test_recording_line_says_when_it_replaced_one(tmp_path):
    path = tmp_path / "astar.rrd"
    assert recording_text(path, existed=False) == f"recording: {path}"
    assert recording_text(path, existed=True).endswith("(replaced the earlier recording there)")
