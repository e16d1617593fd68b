"""The runnable examples in tools/examples/ do what their docstrings say (CI runs them)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLES = sorted((Path(__file__).resolve().parents[1] / "tools" / "examples").glob("*.py"))
EXPECTED = {
    "build_tiny_library.py": "resumed: 12 replayed",
    "evaluate_grid.py": "nu 1.2 Hz, A_L - A_R +0.1 rad",
    "library_table.py": "BOkNN faster in",
    "solve_goal8.py": "executed reached_goal=True",
}


def test_every_example_is_checked():
    assert sorted(p.name for p in EXAMPLES) == sorted(EXPECTED)


@pytest.mark.slow
@pytest.mark.parametrize("script", EXAMPLES, ids=[p.name for p in EXAMPLES])
def test_example_runs(script, tmp_path):
    proc = subprocess.run(
        [sys.executable, str(script)], capture_output=True, text=True, timeout=600, cwd=tmp_path
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert EXPECTED[script.name] in proc.stdout
    assert "Warning:" not in proc.stderr, proc.stderr[-2000:]  # e.g. a pandas deprecation
