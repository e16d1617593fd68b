"""A package defined here registers a robot (`gaitplan.robots`) and its CPG kind (`gaitplan.cpgs`)."""

from __future__ import annotations

import json
import sys
from importlib import metadata
from pathlib import Path

import pytest
import yaml
from click.testing import CliRunner

from gaitplan import robots
from gaitplan.cli import main
from gaitplan.robots import cpg_kinds

SNAKE_FILE = Path(robots.__file__).parent / "snake7.yaml"


@pytest.fixture
def plugin_package(tmp_path, monkeypatch):
    """`plugin_robots` 0.1 on a temporary sys.path entry: a module and its .dist-info."""
    raw = yaml.safe_load(SNAKE_FILE.read_text())
    raw.update(
        name="plugin-snake",
        description="snake7 with short evaluation times, from a plugin package",
        mjcf={"package": "gaitplan.robots", "resource": "snake7.xml"},
        rest_settle_s=0.2,
        settle_duration_s=0.5,
        measure_duration_s=1.0,
        primitive_duration_s=0.5,
        short_primitive_durations_s=[0.24],
        cpg={"kind": "plugin-double-chain"},  # the CPG kind the same package registers
    )
    package = tmp_path / "plugin_robots"
    package.mkdir()
    (package / "robot.yaml").write_text(yaml.safe_dump(raw))
    (package / "__init__.py").write_text(
        "from pathlib import Path\n\n\ndef robot():\n    return Path(__file__).parent / 'robot.yaml'\n"
        "\n\ndef cpg(spec):\n    from gaitplan.cpg import SnakeCPG\n\n    return SnakeCPG()\n"
    )
    info = tmp_path / "plugin_robots-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: plugin-robots\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text(
        "[gaitplan.robots]\nplugin-snake = plugin_robots:robot\n\n"
        "[gaitplan.cpgs]\nplugin-double-chain = plugin_robots:cpg\n"
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    robots.load_plugins.cache_clear()
    cpg_kinds._kinds.cache_clear()
    assert any(ep.name == "plugin-snake" for ep in metadata.entry_points(group="gaitplan.robots"))
    yield
    robots.ROBOTS.pop("plugin-snake", None)
    robots.load_plugins.cache_clear()
    cpg_kinds._kinds.cache_clear()
    sys.modules.pop("plugin_robots", None)


def test_a_plugin_robot_is_listed_with_its_source_and_evaluated(plugin_package):
    result = CliRunner().invoke(main, ["robots", "--json"])
    assert result.exit_code == 0, result.output
    sources = {s["name"]: s["source"] for s in json.loads(result.output)}
    assert sources["plugin-snake"] == "plugin"
    assert sources["snake7"] == sources["superball"] == "built-in"
    assert robots.get_robot("plugin-snake").cpg == "plugin-double-chain"

    result = CliRunner().invoke(main, ["evaluate", "--robot", "plugin-snake", "--json"])
    assert result.exit_code == 0, result.output
    outcome = json.loads(result.output)
    assert outcome["forward_velocity_m_s"] > 0.05 and not outcome["diverged"], outcome
    assert outcome["transition"]["duration_s"] == 0.5  # the plugin's own primitive time


def test_without_the_plugin_the_robot_is_unknown():
    result = CliRunner().invoke(main, ["evaluate", "--robot", "plugin-snake", "--json"])
    assert result.exit_code == 1 and "unknown robot 'plugin-snake'" in result.output
