"""2-D behaviour spaces (yaw-rate bins × forward-speed bins, `speed_bin_edges_m_s` in a robot
file): cells, what the builders fill, and the version-4 library that holds them."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml
from click.testing import CliRunner

from gaitplan.cli import main
from gaitplan.errors import InputError, LibraryFormatError
from gaitplan.learn.channels import Channels
from gaitplan.learn.gp_elites import band_gain
from gaitplan.library import load_library
from gaitplan.robots import get_robot
from gaitplan.robots.file import load_robot_file

# one worker builds the module's library fixture once (`--dist loadgroup`)
pytestmark = pytest.mark.xdist_group("behaviour-space")
ROBOT_2D = Path("tools/experiments/planning_libraries/robots/snake7_2d.yaml").resolve()


def test_a_cell_is_a_yaw_rate_bin_and_a_speed_band():
    spec = get_robot(str(ROBOT_2D))
    assert spec.speed_bin_edges_m_s == (0.1, 0.7, 1.6)
    assert (spec.n_yaw_bins, spec.n_speed_bins, spec.n_bins) == (15, 2, 30)
    assert spec.bin_of(0.0, 0.5) == 7 * 2 + 0 and spec.bin_of(0.0, 1.0) == 7 * 2 + 1
    assert spec.bin_of(0.0, 1.7) is None and spec.bin_of(95.0, 1.0) is None
    assert spec.bin_ranges(15) == ((-6.0, 6.0), (0.7, 1.6))
    assert spec.bin_label(15) == "[-6, 6) deg/s × [0.7, 1.6) m/s"
    with pytest.raises(ValueError, match="needs the forward speed"):
        spec.bin_of(0.0)
    # the second axis is part of the model (it decides an outcome's bin); the 1-D snake7's is not
    assert spec.model_hash() != get_robot("snake7").model_hash()
    assert get_robot("snake7").bin_of(0.0) == 7 and get_robot("snake7").n_speed_bins == 1


def test_neighbourhoods_are_taken_in_both_axes():
    channels = Channels(30, 9, n_speed_bins=2)
    assert channels.neighbourhood(15, 0) == (15,)
    assert channels.neighbourhood(15, 1) == (12, 13, 14, 15, 16, 17)
    assert channels.neighbourhood(0, 1) == (0, 1, 2, 3)
    assert Channels(15, 9).neighbourhood(0, 1) == (0, 1)


def test_band_gain_is_the_expected_qd_gain_of_a_speed_band():
    """E[(V − best)⁺ · 1(V in [low, high))] against a Monte Carlo estimate."""
    rng = np.random.default_rng(0)
    mean, std = np.array([0.6, 1.0]), np.array([0.2, 0.3])
    best, low, high = np.array([0.0, 0.8]), np.array([0.1, 0.7]), np.array([0.7, 1.6])
    exact = band_gain(mean, std, best, low, high)
    for i in range(2):
        v = rng.normal(mean[i], std[i], 400_000)
        for k in range(2):
            inside = (v >= low[k]) & (v < high[k])
            mc = np.mean(np.maximum(v - best[k], 0.0) * inside)
            assert abs(exact[i, k] - mc) < 3e-3, (i, k, exact[i, k], mc)


def _robot_file(tmp_path, **changes) -> Path:
    raw = yaml.safe_load(ROBOT_2D.read_text())
    raw.update(name=f"snake7-2d-{tmp_path.name[-12:]}", **changes)
    path = tmp_path / "robot.yaml"
    path.write_text(yaml.safe_dump(raw))
    return path


@pytest.mark.parametrize(
    "edges, fragment",
    [
        ([0.7, 0.1], "speed_bin_edges_m_s must be strictly increasing"),
        ([0.1], "speed_bin_edges_m_s"),
        (list(np.linspace(0.1, 2.0, 100)), "behaviour cells (yaw-rate bins × speed bins)"),
    ],
)
def test_bad_speed_edges_are_refused_naming_the_key(tmp_path, edges, fragment):
    with pytest.raises(InputError) as err:
        load_robot_file(_robot_file(tmp_path, speed_bin_edges_m_s=[float(e) for e in edges]))
    assert fragment in str(err.value) and "\n" not in str(err.value)


@pytest.fixture(scope="module")
def built_2d(tmp_path_factory):
    """A small GP-Elites build of the 2-D snake: its library file and what it printed."""
    out = tmp_path_factory.mktemp("b2d")
    args = ["build-library", "--robot", str(ROBOT_2D), "--method", "gp-elites"]
    args += ["--budget", "30", "--workers", "1", "--no-switches", "--quiet"]
    args += ["--run-dir", str(out / "run"), "--out", str(out / "lib.json")]
    result = CliRunner().invoke(main, args)
    return result, out / "lib.json"


def test_a_2d_build_fills_cells_of_both_speed_bands(built_2d):
    result, path = built_2d
    assert result.exit_code == 0, result.output
    spec = get_robot(str(ROBOT_2D))
    library = load_library(path, spec)
    assert library.schema_version == 4 and library.speed_bin_edges_m_s == (0.1, 0.7, 1.6)
    assert library.short_primitives is None
    for g in library.gaits:
        assert g.bin == spec.bin_of(g.yaw_rate_deg_s, g.forward_velocity_m_s)
    assert {g.bin % 2 for g in library.gaits} == {0, 1}  # slow and fast gaits
    shown = CliRunner().invoke(main, ["show", str(path), "--robot", str(ROBOT_2D)])
    assert shown.exit_code == 0 and "deg/s × [0.1, 0.7) m/s" in shown.output


def _rewritten(tmp_path, path: Path, edit) -> Path:
    d = json.loads(path.read_text())
    edit(d)
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(d))
    return bad


@pytest.mark.parametrize(
    "edit, fragment",
    [
        (
            lambda d: d.update(schema_version=3),
            "speed_bin_edges_m_s is not part of schema_version 3",
        ),
        (lambda d: d.pop("speed_bin_edges_m_s"), "speed_bin_edges_m_s must be the snake7-2d speed"),
        (
            lambda d: d.update(speed_bin_edges_m_s=[0.1, 0.8, 1.6]),
            "speed_bin_edges_m_s must be the snake7-2d speed bins [0.1, 0.7, 1.6]",
        ),
        (
            lambda d: d["gaits"][0].update(forward_velocity_m_s=1.65),
            "gaits[0].forward_velocity_m_s must be in its bin's speeds",
        ),
        (lambda d: d["gaits"][0].update(bin=30), "gaits[0].bin must be an integer < 30"),
    ],
)
def test_a_2d_library_is_checked_against_its_cells(built_2d, tmp_path, edit, fragment):
    _, path = built_2d
    with pytest.raises(LibraryFormatError) as err:
        load_library(_rewritten(tmp_path, path, edit), get_robot(str(ROBOT_2D)))
    assert fragment in str(err.value) and "\n" not in str(err.value)
