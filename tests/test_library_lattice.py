"""Nav2 Smac state-lattice export: the fields Nav2's reader takes, with their types; poses from
the start cell along the start heading, a cell apart; snapped ends; bad flags refused."""

from __future__ import annotations

import hashlib
import json
import math
from pathlib import Path

import pytest
from click.testing import CliRunner

from gaitplan import api
from gaitplan.cli import main
from gaitplan.errors import InputError
from gaitplan.library import load_library
from gaitplan.library.lattice import library_lattice, parse_lattice, write_lattice

ROOT = Path(__file__).resolve().parents[1]
LIBRARIES = ["libraries/snake7_boknn.json", "libraries/snake7_mc.json"]
# what nav2_smac_planner's utils.hpp reads with json.at(...).get_to(...), and the C++ types
METADATA_FIELDS = {
    "motion_model": str, "turning_radius": float, "grid_resolution": float,
    "num_of_headings": int, "heading_angles": list, "number_of_trajectories": int,
}  # fmt: skip
PRIMITIVE_FIELDS = {
    "trajectory_id": int, "start_angle_index": int, "end_angle_index": int, "left_turn": bool,
    "trajectory_radius": float, "trajectory_length": float, "arc_length": float,
    "straight_length": float, "poses": list,
}  # fmt: skip


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


@pytest.mark.parametrize("path", LIBRARIES)
def test_fields_types_and_round_trip(path, tmp_path):
    library = load_library(ROOT / path)
    out = tmp_path / "lattice.json"
    written = write_lattice(library, 0.05, 16, out)
    raw = json.loads(out.read_text())
    assert set(raw) >= {"version", "date_generated", "lattice_metadata", "primitives"}
    for key, kind in METADATA_FIELDS.items():
        assert isinstance(raw["lattice_metadata"][key], kind), key
    assert raw["lattice_metadata"]["number_of_trajectories"] == len(raw["primitives"])
    assert len(raw["lattice_metadata"]["heading_angles"]) == 16
    for p in raw["primitives"]:
        for key, kind in PRIMITIVE_FIELDS.items():
            assert isinstance(p[key], kind) and not (kind is int and isinstance(p[key], bool))
        assert all(
            len(pose) == 3 and all(isinstance(v, float) for v in pose) for pose in p["poses"]
        )
    back = parse_lattice(out.read_text())  # Nav2's rules: groups in heading order, ends on cells
    assert back.primitives == written.primitives
    assert (back.resolution_m, back.n_angles) == (0.05, 16)
    assert back.turning_radius_m == written.turning_radius_m
    assert back.turning_radius_m == min(
        p.trajectory_radius_m for p in back.primitives if p.arc_length_m
    )
    assert len(back.primitives) + written.n_dropped == 16 * len(library.gaits)
    assert [p.trajectory_id for p in back.primitives] == list(range(len(back.primitives)))


@pytest.mark.parametrize("path", LIBRARIES)
def test_poses_leave_the_origin_along_the_start_heading_a_cell_apart(path):
    library = load_library(ROOT / path)
    resolution, n_angles = 0.05, 16
    lattice = library_lattice(library, resolution, n_angles)
    angles = lattice.heading_angles_rad
    by_bin = {g.bin: g.transition for g in library.gaits}
    for p in lattice.primitives:
        start = angles[p.start_angle_index]
        poses = [(0.0, 0.0, start), *p.poses]
        steps = [math.dist(a[:2], b[:2]) for a, b in zip(poses, poses[1:])]
        assert max(steps) <= resolution + 1e-9, (p.trajectory_id, max(steps))
        turns = [abs(_wrap(b[2] - a[2])) for a, b in zip(poses, poses[1:])]
        assert max(turns) <= math.pi / n_angles + 1e-9
        t = by_bin[p.gait_bin]
        # the first step goes where the gait heads: along the start heading, turned by its yaw
        x, y, _ = p.poses[0]
        assert abs(_wrap(math.atan2(y, x) - start)) < math.pi / 4
        # the end is the gait's expected motion, rotated by the start heading, snapped to the grid
        c, s = math.cos(start), math.sin(start)
        ex, ey = c * t.dx_m - s * t.dy_m, s * t.dx_m + c * t.dy_m
        end = p.poses[-1]
        assert (
            abs(end[0] - ex) <= resolution / 2 + 1e-9 and abs(end[1] - ey) <= resolution / 2 + 1e-9
        )
        assert abs(_wrap(end[2] - start - t.dtheta_rad)) <= math.pi / n_angles + 1e-9
        assert p.left_turn == (t.dtheta_rad > 0 or p.end_angle_index == p.start_angle_index)
        assert math.isclose(p.arc_length_m + p.straight_length_m, p.trajectory_length_m)


def test_the_check_refuses_an_end_pose_off_the_grid(tmp_path):
    lattice = library_lattice(load_library(ROOT / LIBRARIES[0]), 0.05, 8)
    raw = lattice.to_dict()
    raw["primitives"][5]["poses"][-1][0] += 0.01
    with pytest.raises(ValueError, match=r"primitives\[5\] \(trajectory 5\): last pose x"):
        parse_lattice(json.dumps(raw))
    raw = lattice.to_dict()
    raw["primitives"][3]["end_angle_index"] = (raw["primitives"][3]["end_angle_index"] + 1) % 8
    with pytest.raises(ValueError, match=r"trajectory 3\): last yaw"):
        parse_lattice(json.dumps(raw))
    raw = lattice.to_dict()
    raw["primitives"].reverse()  # Nav2 groups them by position: start angles must ascend
    with pytest.raises(ValueError, match="start_angle_index must run"):
        parse_lattice(json.dumps(raw))


def test_a_coarse_lattice_leaves_out_gaits_that_end_where_they_start():
    library = load_library(ROOT / LIBRARIES[0])
    lattice = library_lattice(library, 3.0, 4)
    assert lattice.n_dropped > 0
    assert len(lattice.primitives) + lattice.n_dropped == 4 * len(library.gaits)
    assert all(p.poses[-1][:2] != (0.0, 0.0) or p.end_angle_index != p.start_angle_index
               for p in lattice.primitives)  # fmt: skip
    with pytest.raises(InputError, match="use a finer lattice"):
        library_lattice(library, 50.0, 1)
    with pytest.raises(InputError, match="no gait turns by half a heading bin"):
        library_lattice(load_library(ROOT / "libraries/superball_gp-elites.json"), 0.05, 8)


def test_api_refuses_writing_over_the_library(tmp_path):
    lib = tmp_path / "lib.json"
    lib.write_bytes((ROOT / LIBRARIES[0]).read_bytes())
    with pytest.raises(InputError, match="input"):
        api.export_lattice(lib, lib)


def _digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def test_cli_writes_a_control_set(tmp_path):
    out = tmp_path / "lattice.json"
    result = CliRunner().invoke(
        main, ["export-lattice", str(ROOT / LIBRARIES[0]), "--out", str(out)]
    )
    assert result.exit_code == 0, result.output
    lattice = parse_lattice(out.read_text())
    assert f"{len(lattice.primitives)} primitives (16 headings, 0.05 m" in result.output


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--resolution", "0"], "--resolution"),
        (["--resolution", "nan"], "--resolution"),
        (["--resolution", "-1"], "--resolution"),
        (["--angles", "0"], "--angles"),
        (["--angles", "100000"], "--angles"),
        (["--angles", "many"], "--angles"),
        (["--resolution", "50", "--angles", "1"], "finer lattice"),
        (["--out", "{lib}"], "input"),
        (["--robot", "no-such-robot"], "no-such-robot"),
    ],
)
def test_cli_bad_flags_are_one_line_and_exit_1(tmp_path, args, fragment):
    lib = tmp_path / "lib.json"
    lib.write_bytes((ROOT / LIBRARIES[0]).read_bytes())
    before = _digest(lib)
    out = tmp_path / "out.json"
    args = [a.replace("{lib}", str(lib)) for a in args]
    argv = ["export-lattice", str(lib), *([] if "--out" in args else ["--out", str(out)]), *args]
    result = CliRunner().invoke(main, argv)
    lines = result.stderr.strip().splitlines()
    assert result.exit_code == 1, (result.exit_code, result.output)
    assert len(lines) == 1 and lines[0].startswith("error: "), lines
    assert fragment.lower() in lines[0].lower(), lines[0]
    assert not out.exists() and _digest(lib) == before
