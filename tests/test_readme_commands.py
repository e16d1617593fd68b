"""CI runs the README's test command verbatim, and the README's first command installs no extra."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _first_command(section: str) -> str:
    text = (ROOT / "README.md").read_text()
    block = re.search(rf"## {section}\n.*?```bash\n(.*?)```", text, re.S)
    assert block, section
    return block.group(1).splitlines()[0].split("  #")[0].strip()


def test_ci_runs_the_readmes_test_command():
    command = _first_command("Test")
    assert "pip install -e '.[test]'" in command and "-n auto" in command
    assert command in (ROOT / ".ci" / "run").read_text().splitlines()


def test_the_first_command_installs_what_solve_needs_only():
    command = _first_command("Set up and run")
    assert "pip install -e . " in command and "[" not in command
    assert command.endswith("gaitplan solve scenarios/goal8.yaml")
