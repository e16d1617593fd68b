"""A gait library as an SBPL lattice motion-primitive file (`.mprim`), for ROS/SBPL planners.

Format (SBPL's `EnvironmentNAVXYTHETALAT::ReadMotionPrimitives`): a header
``resolution_m:``, ``numberofangles:``, ``totalnumberofprimitives:``, then per primitive
``primID:``, ``startangle_c:``, ``endpose_c: x_c y_c theta_c``, ``additionalactioncostmult:``,
``intermediateposes: n`` and n lines ``x_m y_m theta_rad`` relative to the start cell's centre,
headings absolute. SBPL refuses a primitive unless its last pose discretises to its end cell:
``CONTXY2DISC(resolution/2 + x)`` and ``ContTheta2Disc(theta)`` (see `discretise`).

For every start angle k (of K) and every gait g, primitive ``g`` of angle k is the gait's
expected transition rotated by the start heading ``2πk/K``; its end pose is snapped to the
lattice (the nearest cell and heading bin) and the poses between follow a constant-twist arc
whose drift to that snapped end is spread linearly along it. A version-4 library's short
primitives follow, ``n·(k+1) + g`` for short duration k (`GaitLibrary.primitives`). Every action
cost multiplier is 1 (SBPL's cost grows with the distance a primitive covers).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from gaitplan.errors import InputError
from gaitplan.evaluate.outcome import Transition
from gaitplan.files import check_output_path, write_atomic
from gaitplan.library.format import GaitLibrary, load_library

__all__ = [
    "MprimFile",
    "check_lattice_args",
    "export_mprim",
    "Primitive",
    "discretise",
    "library_mprim",
    "parse_mprim",
    "snapped_arc",
    "write_mprim",
]

INTERMEDIATE_POSES = 10
MAX_ANGLES = 360


@dataclass(frozen=True)
class Primitive:
    prim_id: int
    start_angle_c: int
    end_pose_c: tuple[int, int, int]
    cost_mult: int
    poses: tuple[tuple[float, float, float], ...]  # (x m, y m, theta rad)


@dataclass(frozen=True)
class MprimFile:
    resolution_m: float
    n_angles: int
    primitives: tuple[Primitive, ...]

    def text(self) -> str:
        lines = [
            f"resolution_m: {self.resolution_m:.6f}",
            f"numberofangles: {self.n_angles}",
            f"totalnumberofprimitives: {len(self.primitives)}",
        ]
        for p in self.primitives:
            lines += [
                f"primID: {p.prim_id}",
                f"startangle_c: {p.start_angle_c}",
                f"endpose_c: {p.end_pose_c[0]} {p.end_pose_c[1]} {p.end_pose_c[2]}",
                f"additionalactioncostmult: {p.cost_mult}",
                f"intermediateposes: {len(p.poses)}",
            ]
            lines += [f"{x:.4f} {y:.4f} {theta:.4f}" for x, y, theta in p.poses]
        return "\n".join(lines) + "\n"


def _cont_xy_to_disc(x_m: float, resolution_m: float) -> int:
    """SBPL's CONTXY2DISC: truncation toward zero, one less for negatives."""
    return int(x_m / resolution_m) if x_m >= 0 else int(x_m / resolution_m) - 1


def _cont_theta_to_disc(theta_rad: float, n_angles: int) -> int:
    """SBPL's ContTheta2Disc: the bin centred on 2πk/K."""
    shifted = (theta_rad + math.pi / n_angles) % (2 * math.pi)
    return int(shifted / (2 * math.pi) * n_angles) % n_angles


def discretise(
    pose: tuple[float, float, float], resolution_m: float, n_angles: int
) -> tuple[int, int, int]:
    """The end cell SBPL derives from a primitive's last pose (relative to the start cell's centre)."""
    x, y, theta = pose
    half = resolution_m / 2
    return (
        _cont_xy_to_disc(half + x, resolution_m),
        _cont_xy_to_disc(half + y, resolution_m),
        _cont_theta_to_disc(theta, n_angles),
    )


MIN_RESOLUTION_M = 1e-3  # the file writes it with 6 decimals; a lattice cell under 1 mm is a typo
MAX_RESOLUTION_M = 100.0


def check_lattice_args(library: GaitLibrary, resolution_m: float, n_angles: int) -> None:
    """InputError (naming ``--resolution`` / ``--angles``) unless a lattice can be exported."""
    low, high = MIN_RESOLUTION_M, MAX_RESOLUTION_M
    if not (math.isfinite(resolution_m) and low <= resolution_m <= high) or not math.isclose(
        round(resolution_m, 6), resolution_m, rel_tol=1e-9
    ):
        raise InputError(
            f"--resolution must be a finite number in [{low:g}, {high:g}] m with at most 6 "
            f"decimals (what an .mprim file holds), got {resolution_m!r}"
        )
    if isinstance(n_angles, bool) or not (1 <= n_angles <= MAX_ANGLES):
        raise InputError(f"--angles must be between 1 and {MAX_ANGLES}, got {n_angles!r}")
    if not library.gaits:
        raise InputError("the library holds no gaits: nothing to export")


def library_mprim(library: GaitLibrary, resolution_m: float, n_angles: int) -> MprimFile:
    """Every gait from every start angle; `resolution_m` > 0, 1 ≤ `n_angles` ≤ `MAX_ANGLES`."""
    check_lattice_args(library, resolution_m, n_angles)
    primitives = []
    for k in range(n_angles):
        for g, (_, transition) in enumerate(library.primitives()):
            poses, end = snapped_arc(transition, k, n_angles, resolution_m, INTERMEDIATE_POSES)
            end_c = (end[0], end[1], end[2] % n_angles)
            primitives.append(Primitive(g, k, end_c, 1, poses))
    return MprimFile(resolution_m, n_angles, tuple(primitives))


def snapped_arc(
    transition: Transition, start_c: int, n_angles: int, resolution_m: float, n_poses: int
) -> tuple[tuple[tuple[float, float, float], ...], tuple[int, int, int]]:
    """`transition` from start heading bin `start_c` (of `n_angles`) on a `resolution_m` lattice:
    `n_poses` ≥ 2 poses (x m, y m, θ rad in [0, 2π)) from the origin at heading ``2π·start_c/K``
    along the constant-twist arc, its drift to the snapped end spread linearly along it, and the
    end (x cells, y cells, θ bins) — θ not wrapped, so ``end[2] - start_c`` is the bins turned."""
    step = 2 * math.pi / n_angles
    start = start_c * step
    last = n_poses - 1
    t = transition
    arc = [_arc_pose(t.dx_m, t.dy_m, t.dtheta_rad, s / last, start) for s in range(n_poses)]
    end_x, end_y = round(arc[-1][0] / resolution_m), round(arc[-1][1] / resolution_m)
    end_theta_c = round((start + t.dtheta_rad) / step)
    snapped = (end_x * resolution_m, end_y * resolution_m, end_theta_c * step)
    drift = [snapped[i] - arc[-1][i] for i in range(3)]
    poses = tuple(
        (
            arc[s][0] + drift[0] * s / last,
            arc[s][1] + drift[1] * s / last,
            _wrap(arc[s][2] + drift[2] * s / last),
        )
        for s in range(n_poses)
    )
    return poses, (end_x, end_y, end_theta_c)


def _arc_pose(
    dx: float, dy: float, dtheta: float, s: float, start: float
) -> tuple[float, float, float]:
    """Fraction `s` of the constant-twist motion to (dx, dy, dtheta), rotated by `start` rad."""
    if abs(dtheta) < 1e-9:
        x, y = s * dx, s * dy
    else:  # the twist whose exponential is the transition, scaled by s
        half = dtheta / 2
        scale = half / math.tan(half)
        vx = scale * dx + half * dy
        vy = -half * dx + scale * dy  # (vx, vy): body velocity · duration
        a = s * dtheta
        x = (math.sin(a) * vx - (1 - math.cos(a)) * vy) / dtheta
        y = ((1 - math.cos(a)) * vx + math.sin(a) * vy) / dtheta
    c, sn = math.cos(start), math.sin(start)
    return (c * x - sn * y, sn * x + c * y, start + s * dtheta)  # heading not wrapped


def _wrap(theta: float) -> float:
    """Heading in [0, 2π), as SBPL's files write it."""
    return theta % (2 * math.pi)


def write_mprim(
    library: GaitLibrary, resolution_m: float, n_angles: int, path: str | Path
) -> MprimFile:
    """Export `library` to `path` (written atomically); returns what was written."""
    mprim = library_mprim(library, resolution_m, n_angles)
    write_atomic(path, mprim.text())
    return mprim


def parse_mprim(text: str) -> MprimFile:
    """Read an `.mprim` file back and apply SBPL's own check: every primitive's last pose
    discretises to its `endpose_c` (ValueError naming the primitive otherwise)."""
    tokens = iter(text.split())

    def field(name: str) -> str:
        key = next(tokens)
        if key != name:
            raise ValueError(f"expected {name!r}, got {key!r}")
        return next(tokens)

    resolution = float(field("resolution_m:"))
    n_angles = int(field("numberofangles:"))
    total = int(field("totalnumberofprimitives:"))
    primitives = []
    for _ in range(total):
        prim_id = int(field("primID:"))
        start = int(field("startangle_c:"))
        end = (int(field("endpose_c:")), int(next(tokens)), int(next(tokens)))
        mult = int(field("additionalactioncostmult:"))
        n = int(field("intermediateposes:"))
        poses = tuple(
            (float(next(tokens)), float(next(tokens)), float(next(tokens))) for _ in range(n)
        )
        if discretise(poses[-1], resolution, n_angles) != end:
            raise ValueError(
                f"primitive {prim_id} of start angle {start}: last pose {poses[-1]} does not "
                f"discretise to endpose_c {end}"
            )
        primitives.append(Primitive(prim_id, start, end, mult, poses))
    if next(tokens, None) is not None:
        raise ValueError("text after the last primitive")
    return MprimFile(resolution, n_angles, tuple(primitives))


def export_mprim(
    library_path: str | Path, resolution_m: float, n_angles: int, out_path: str | Path
) -> MprimFile:
    """`gaitplan export-mprim`: the library file at `library_path` to `out_path`, which must not
    be the library; every argument is checked before anything is written."""
    check_output_path(out_path, inputs=[library_path], flag="--out")
    library = load_library(library_path)
    return write_mprim(library, resolution_m, n_angles, out_path)
