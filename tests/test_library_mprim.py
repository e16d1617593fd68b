"""SBPL `.mprim` export: both shipped libraries round-trip under the format's own rule."""

from __future__ import annotations

import math

import pytest

from gaitplan.errors import InputError
from gaitplan.library import load_library
from gaitplan.library.mprim import discretise, library_mprim, parse_mprim, write_mprim

LIBRARIES = ["libraries/snake7_boknn.json", "libraries/snake7_mc.json"]


@pytest.mark.parametrize("path", LIBRARIES)
def test_export_round_trips_with_sbpls_end_pose_rule(path, tmp_path):
    library = load_library(path)
    out = tmp_path / "lib.mprim"
    written = write_mprim(library, 0.025, 16, out)
    back = parse_mprim(out.read_text())  # raises unless every last pose discretises to endpose_c
    assert back.resolution_m == 0.025 and back.n_angles == 16
    assert len(back.primitives) == 16 * len(library.gaits)
    assert [p.end_pose_c for p in back.primitives] == [p.end_pose_c for p in written.primitives]
    # the end cell is the gait's expected motion to within one cell and one heading bin
    for p in back.primitives[: len(library.gaits)]:  # start angle 0: unrotated
        t = library.gaits[p.prim_id].transition
        assert abs(p.end_pose_c[0] * 0.025 - t.dx_m) <= 0.0125 + 1e-9
        assert abs(p.end_pose_c[1] * 0.025 - t.dy_m) <= 0.0125 + 1e-9
        assert p.poses[0] == (0.0, 0.0, 0.0)
        steps = [
            (b[2] - a[2] + math.pi) % (2 * math.pi) - math.pi for a, b in zip(p.poses, p.poses[1:])
        ]
        assert max(abs(d) for d in steps) < abs(t.dtheta_rad) / 9 + 2 * math.pi / 16 / 9 + 1e-3


def test_the_check_refuses_a_primitive_whose_last_pose_misses_its_end_cell(tmp_path):
    text = library_mprim(load_library(LIBRARIES[0]), 0.05, 8).text()
    lines = text.splitlines()
    i = next(k for k, line in enumerate(lines) if line.startswith("endpose_c:"))  # primitive 0
    x, y, theta = (int(v) for v in lines[i].split()[1:])
    lines[i] = f"endpose_c: {x + 3} {y} {theta}"
    with pytest.raises(ValueError, match="primitive 0 of start angle 0: last pose"):
        parse_mprim("\n".join(lines))


def test_sbpl_discretisation_of_negative_and_wrapped_poses():
    assert discretise((-0.05, 0.0, 0.0), 0.05, 16) == (-1, 0, 0)
    assert discretise((0.049, -0.026, 2 * math.pi - 0.01), 0.05, 16) == (1, -1, 0)
    assert discretise((0.0, 0.0, math.pi / 2), 0.05, 16) == (0, 0, 4)


@pytest.mark.parametrize(
    ("resolution", "angles", "message"),
    [(0.0, 16, "--resolution must be"), (-1.0, 16, "--resolution"), (math.nan, 16, "--resolution"),
     (0.05, 0, "--angles must be between 1"), (0.05, 100_000, "--angles")],
)  # fmt: skip
def test_bad_resolution_or_angles_are_refused(resolution, angles, message):
    with pytest.raises(InputError, match=message):
        library_mprim(load_library(LIBRARIES[0]), resolution, angles)
