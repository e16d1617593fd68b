"""Write gaitplan/robots/superball.xml, the 6-bar tensegrity, from its few design numbers.

    python -m gaitplan.robots.superball_mjcf [--check]
    (or python tools/make_superball_mjcf.py [--check], the same)

Geometry: the classic "expanded octahedron". Three pairs of parallel rods of length L lie along
the x, y and z axes, each pair L/2 apart; its 12 end nodes are the vertices of an icosahedron
(not a regular one), and the 24 cables are the icosahedron's edges except the 6 short edges
that join the two ends of a parallel pair. With rod separation L/2 every cable has the same
length sqrt(1.5)·L/2, the equal-tension equilibrium. The 24 cables split into 8 closed
triangles (one per octant); the two triangles of the (+,+,+) and (−,−,−) octants are the
actuated "left" and "right" triangles, and the single 6-cable cycle that takes one cable from
each of the other six triangles is the actuated ring (thesis §3.2: every face then has an
actuated cable). The body is turned so that the left triangle faces +y: with the ring rolling
it forward, the robot travels in the xz plane and the triangles steer.

Every cable is a pull-only actuator on a spatial tendon, so none can push when slack, damping
included: actuated cables are position actuators on the tendon length (ctrl = rest length,
forcerange −F..0); passive cables are the same law with a fixed rest length (affine bias, no
control gain). `--check` exits 1 if the committed XML differs from what this script writes.

`mjcf(mirror=True)` writes the same robot reflected through the vertical xz plane (world
y -> -y after the body is placed): every cable keeps its name on its mirror image, so driving
it with a gait's setpoints is the mirror image of that gait on the original (the mirror test,
tests/test_superball_mirror.py and tools/experiments/superball_mirror).
"""

from __future__ import annotations

import argparse
import itertools
import sys
from pathlib import Path

import numpy as np

from gaitplan.files import write_atomic
from gaitplan.robots.superball import (
    CABLE_DAMPING_N_S_M,
    CABLE_MAX_TENSION_N,
    CABLE_REST_LENGTH_M,
    CABLE_STIFFNESS_N_M,
    INTEGRATOR,
    MIN_REST_LENGTH_M,
    ROD_AXIAL_RADIUS_M,
    ROD_LENGTH_M,
    ROD_MASS_KG,
    ROD_RADIUS_M,
    TIMESTEP_S,
)

OUT = Path(__file__).resolve().parent / "superball.xml"
MIRROR = np.diag([1.0, -1.0, 1.0])  # the mirror test's reflection: world y -> -y


def node_positions(rod_length_m: float) -> np.ndarray:
    """The 12 end nodes ``(12, 3)`` m; rod k joins nodes 2k and 2k + 1."""
    h, s = rod_length_m / 2.0, rod_length_m / 4.0
    rods = []
    for sy in (1, -1):  # rods 0, 1 along z
        rods += [(0, sy * s, -h), (0, sy * s, h)]
    for sz in (1, -1):  # rods 2, 3 along x
        rods += [(-h, 0, sz * s), (h, 0, sz * s)]
    for sx in (1, -1):  # rods 4, 5 along y
        rods += [(sx * s, -h, 0), (sx * s, h, 0)]
    return np.array(rods, dtype=float)


def cable_topology(nodes: np.ndarray) -> dict[str, list[tuple[int, int]]]:
    """Cables by role: 'ring' (6, in cycle order), 'left' (3), 'right' (3), 'passive' (12)."""
    n = len(nodes)
    dist = np.linalg.norm(nodes[:, None] - nodes[None], axis=2)
    length = np.sqrt(1.5) * dist[0, 1] / 2.0  # every cable, at rod separation L/2
    cables = [(i, j) for i in range(n) for j in range(i + 1, n) if abs(dist[i, j] - length) < 1e-9]
    assert len(cables) == 24
    cable_set = set(cables)
    closed = [
        t
        for t in itertools.combinations(range(n), 3)
        if all(e in cable_set for e in itertools.combinations(t, 2))
    ]
    assert len(closed) == 8
    octant = {t: tuple(np.sign(nodes[list(t)].sum(axis=0)).astype(int)) for t in closed}
    left = next(t for t in closed if octant[t] == (1, 1, 1))
    right = next(t for t in closed if octant[t] == (-1, -1, -1))
    others = [t for t in closed if t not in (left, right)]
    ring = None
    for choice in itertools.product(*[list(itertools.combinations(t, 2)) for t in others]):
        adjacency: dict[int, list[int]] = {}
        for a, b in choice:
            adjacency.setdefault(a, []).append(b)
            adjacency.setdefault(b, []).append(a)
        if any(len(v) != 2 for v in adjacency.values()):
            continue
        cycle = [choice[0][0], choice[0][1]]
        while len(cycle) < len(adjacency):
            nxt = [v for v in adjacency[cycle[-1]] if v != cycle[-2]][0]
            cycle.append(nxt)
        if len(set(cycle)) == 6 and cycle[0] in adjacency[cycle[-1]]:
            ring = [tuple(sorted((cycle[k], cycle[(k + 1) % 6]))) for k in range(6)]
            break
    assert ring is not None
    sides = {
        "left": list(itertools.combinations(left, 2)),
        "right": list(itertools.combinations(right, 2)),
    }
    actuated = set(ring) | set(sides["left"]) | set(sides["right"])
    passive = [c for c in cables if c not in actuated]
    return {"ring": ring, **sides, "passive": passive}


def body_rotation(nodes: np.ndarray, topo: dict) -> np.ndarray:
    """Rotation (world = R @ body) that lays a closed ring-band triangle flat on the floor and
    turns the left triangle's normal (1, 1, 1) as close to +y as that allows (19.5° tilt)."""
    cables = {c for role in topo.values() for c in role}
    i, j = topo["ring"][0]
    k = next(
        k for k in range(len(nodes)) if {tuple(sorted((i, k))), tuple(sorted((j, k)))} <= cables
    )
    face = [i, j, k]
    p = nodes[face]
    normal = np.cross(p[1] - p[0], p[2] - p[0])
    normal *= np.sign(normal @ p.mean(axis=0))
    z_b = -normal / np.linalg.norm(normal)
    a = np.ones(3) / np.sqrt(3.0)
    y_b = a - (a @ z_b) * z_b
    y_b /= np.linalg.norm(y_b)
    return np.stack([np.cross(y_b, z_b), y_b, z_b])


def quat_z_to(direction: np.ndarray) -> np.ndarray:
    """Unit quaternion (w, x, y, z) turning +z onto `direction`."""
    d = direction / np.linalg.norm(direction)
    z = np.array([0.0, 0.0, 1.0])
    w = 1.0 + float(z @ d)
    if w < 1e-9:
        return np.array([0.0, 1.0, 0.0, 0.0])
    q = np.array([w, *np.cross(z, d)])
    return q / np.linalg.norm(q)


def world_nodes(mirror: bool = False) -> tuple[np.ndarray, dict[str, list[tuple[int, int]]]]:
    """The 12 end nodes ``(12, 3)`` m as placed in the world (before settling) and the cables by
    role; `mirror` reflects the placed body through the xz plane."""
    body_nodes = node_positions(ROD_LENGTH_M)
    topo = cable_topology(body_nodes)
    nodes = body_nodes @ body_rotation(body_nodes, topo).T
    # resting height: lowest node a rod radius above the floor, plus a 2 cm drop
    nodes[:, 2] += ROD_RADIUS_M - nodes[:, 2].min() + 0.02
    if mirror:
        nodes = nodes @ MIRROR.T
    return nodes, topo


def mjcf(mirror: bool = False) -> str:
    """The MJCF text; `mirror` gives the mirror-image robot (module docstring)."""
    nodes, topo = world_nodes(mirror)
    names = {}
    for role in ("ring", "left", "right", "passive"):
        for k, (i, j) in enumerate(topo[role]):
            names[(i, j)] = f"{role}{k}"
    f = lambda v: f"{v:.6f}".rstrip("0").rstrip(".")  # noqa: E731
    vec = lambda v: " ".join(f(x) for x in v)  # noqa: E731
    half = ROD_LENGTH_M / 2.0
    # a uniform rod across, but the axial inertia of a 0.075 m tube (end caps with the motors):
    # a bare 25 mm capsule spins up to over 100 rad/s from floor friction
    transverse = ROD_MASS_KG * ROD_LENGTH_M**2 / 12.0
    inertia = (transverse, transverse, ROD_MASS_KG * ROD_AXIAL_RADIUS_M**2)
    lines = [
        "<!-- superball: 6-bar tensegrity (SUPERball-like). GENERATED by",
        "     tools/make_superball_mjcf.py; edit that script, not this file.",
        f"     Rods: {ROD_LENGTH_M} m, {ROD_MASS_KG} kg, radius {ROD_RADIUS_M} m; body rodK,",
        "     end sites nodeN (rod K joins nodes 2K and 2K+1). 24 tension-only cables:",
        "     ring0..5 (actuated ring, in cycle order), left0..2 / right0..2 (actuated",
        f"     triangles, left faces {'-' if mirror else '+'}y at rest), passive0..11."
        " Actuator = tendon name.",
        f"     Cables: k = {CABLE_STIFFNESS_N_M} N/m, damping {CABLE_DAMPING_N_S_M} N s/m,"
        f" rest length {CABLE_REST_LENGTH_M} m,",
        f"     tension capped at {CABLE_MAX_TENSION_N} N. Units: m, kg, s, rad. -->",
        *(
            [
                "<!-- MIRROR IMAGE of superball.xml through the xz plane (y -> -y), for the",
                "     mirror test: each cable keeps its name on its image. -->",
            ]
            if mirror
            else []
        ),
        f'<mujoco model="superball{"-mirror" if mirror else ""}">',
        '  <compiler angle="radian" autolimits="true"/>',
        f'  <option timestep="{TIMESTEP_S:g}" integrator="{INTEGRATOR}" solver="Newton" iterations="50"'
        ' tolerance="1e-8"/>',
        '  <size memory="4M"/>',
        "  <visual>",
        '    <global offwidth="1280" offheight="960"/>',
        "  </visual>",
        "  <default>",
        '    <default class="rod">',
        f'      <geom type="capsule" size="{f(ROD_RADIUS_M)}" mass="{f(ROD_MASS_KG)}"'
        ' rgba="0.3 0.22 0.18 1"',
        '            contype="1" conaffinity="1" condim="3" friction="1.0 0.005 0.0001"/>',
        '      <site type="sphere" size="0.04" rgba="0.2 0.2 0.2 1"/>',
        "    </default>",
        '    <default class="cable">',
        '      <tendon width="0.008" rgba="0.3 0.3 0.9 1"/>',
        "    </default>",
        "  </default>",
        "  <asset>",
        '    <texture name="grid" type="2d" builtin="checker" rgb1="0.82 0.82 0.82"'
        ' rgb2="0.7 0.7 0.7"',
        '             width="512" height="512"/>',
        '    <material name="grid" texture="grid" texrepeat="40 40"/>',
        "  </asset>",
        "  <worldbody>",
        '    <light pos="0 0 6" dir="0 0 -1" directional="true"/>',
        '    <geom name="floor" type="plane" size="100 100 0.1" material="grid" contype="1"'
        ' conaffinity="1"',
        '          friction="1.0 0.005 0.0001"/>',
    ]
    for k in range(6):
        a, b = nodes[2 * k], nodes[2 * k + 1]
        centre = 0.5 * (a + b)
        q = quat_z_to(b - a)
        lines += [
            f'    <body name="rod{k}" pos="{vec(centre)}" quat="{vec(q)}">',
            f'      <freejoint name="rod{k}"/>',
            f'      <inertial pos="0 0 0" mass="{f(ROD_MASS_KG)}" diaginertia="{vec(inertia)}"/>',
            f'      <geom name="rod{k}" class="rod" fromto="0 0 {f(-half)} 0 0 {f(half)}"/>',
            f'      <site name="node{2 * k}" class="rod" pos="0 0 {f(-half)}"/>',
            f'      <site name="node{2 * k + 1}" class="rod" pos="0 0 {f(half)}"/>',
            "    </body>",
        ]
    lines += ["  </worldbody>", "  <tendon>"]
    colours = {
        "ring": "0.95 0.55 0.1 1",
        "left": "0.2 0.75 0.3 1",
        "right": "0.2 0.4 0.95 1",
        "passive": "0.55 0.55 0.55 1",
    }
    for (i, j), name in names.items():
        role = name.rstrip("0123456789")
        lines += [
            f'    <spatial name="{name}" class="cable" rgba="{colours[role]}">',
            f'      <site site="node{i}"/><site site="node{j}"/>',
            "    </spatial>",
        ]
    lines += ["  </tendon>", "  <actuator>"]
    kp, kv = CABLE_STIFFNESS_N_M, CABLE_DAMPING_N_S_M
    force = f"{f(-CABLE_MAX_TENSION_N)} 0"
    for name in names.values():
        if name.startswith("passive"):
            lines.append(
                f'    <general name="{name}" tendon="{name}" gainprm="0" biastype="affine"'
                f' biasprm="{f(kp * CABLE_REST_LENGTH_M)} {f(-kp)} {f(-kv)}"'
                f' forcerange="{force}"/>'
            )
        else:
            lines.append(
                f'    <position name="{name}" tendon="{name}" kp="{f(kp)}" kv="{f(kv)}"'
                f' ctrlrange="{f(MIN_REST_LENGTH_M)} {f(CABLE_REST_LENGTH_M)}"'
                f' forcerange="{force}"/>'
            )
    lines += ["  </actuator>", "  <sensor>"]
    for k in range(6):
        lines.append(f'    <framepos name="com_rod{k}" objtype="body" objname="rod{k}"/>')
    lines.append('    <framezaxis name="up_rod0" objtype="xbody" objname="rod0"/>')
    lines += ["  </sensor>", "</mujoco>", ""]
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="compare, do not write")
    args = parser.parse_args()
    text = mjcf()
    if args.check:
        if OUT.read_text() != text:
            sys.exit(f"{OUT} is out of date; run python -m gaitplan.robots.superball_mjcf")
        return
    write_atomic(OUT, text)
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
