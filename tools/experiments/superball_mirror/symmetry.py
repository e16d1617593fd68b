"""Symmetry group of superball's actuated structure, and of it resting on each face type.

    python tools/experiments/superball_mirror/symmetry.py [--out symmetry.json]

Everything comes from the generator's geometry (gaitplan.robots.superball_mjcf): the 12 end
nodes, the 24 cables and their roles. A symmetry is a permutation of the nodes that keeps every
pairwise distance (so it is an isometry fixing the centre, found by backtracking, its 3x3
matrix fitted exactly); it is a symmetry of the *actuated* structure if it also maps the ring
onto the ring and the two triangles onto the two triangles (possibly swapped). Resting on a
face F, the symmetries that keep the robot on the floor are those that map F onto F; with the
floor horizontal, a proper one is a rotation about the vertical and an improper one is a mirror
through a vertical plane — the only kind that would make the robot's left and right turns
mirror images of each other on that face.

Also checked: every other choice of ring (6-cycle taking one cable from each of the six
non-actuated-triangle closed triangles) and every pair of closed triangles, to say whether any
ring-and-two-triangles pattern on this 6-bar could have a vertical mirror on some face.
"""

from __future__ import annotations

import argparse
import itertools
import json
from pathlib import Path

import numpy as np
from scipy.spatial import ConvexHull

from gaitplan.robots.superball import ROD_LENGTH_M
from gaitplan.robots.superball_mjcf import cable_topology, node_positions, world_nodes

Cable = tuple[int, int]


def isometries(nodes: np.ndarray) -> list[tuple[tuple[int, ...], np.ndarray]]:
    """Every node permutation ``(12,)`` that keeps all distances, with its 3x3 orthogonal map."""
    n = len(nodes)
    dist = np.round(np.linalg.norm(nodes[:, None] - nodes[None], axis=2), 9)
    found = []

    def extend(perm: list[int]) -> None:
        i = len(perm)
        if i == n:
            q, *_ = np.linalg.lstsq(nodes, nodes[perm], rcond=None)
            assert np.allclose(nodes @ q, nodes[perm], atol=1e-9)
            found.append((tuple(perm), q.T))
            return
        for j in range(n):
            if j not in perm and all(dist[i, k] == dist[j, perm[k]] for k in range(i)):
                extend([*perm, j])

    extend([])
    return found


def image(perm: tuple[int, ...], cables) -> set[Cable]:
    return {tuple(sorted((perm[a], perm[b]))) for a, b in cables}


def kind(matrix: np.ndarray) -> str:
    """Name of an orthogonal map of R^3: identity, rotation C_n, inversion, mirror, S_n."""
    det = np.linalg.det(matrix)
    proper = matrix if det > 0 else -matrix
    angle = np.degrees(np.arccos(np.clip((np.trace(proper) - 1) / 2, -1, 1)))
    tol = 1e-3  # degrees: arccos near +-1 keeps only ~1e-6 degree of the matrix's precision
    if det > 0:
        return "identity" if angle < tol else f"C{round(360 / angle)} rotation"
    if angle < tol:
        return "inversion"
    if abs(angle - 180) < tol:
        return "mirror"
    # -R(angle) is a rotoreflection S_n with 360/n = 180 - angle
    return f"S{round(360 / (180 - angle))} rotoreflection"


def actuated_group(group, ring, left, right):
    """The isometries that map the ring onto itself and {left, right} onto itself."""
    ring_set, tri = set(ring), (set(left), set(right))
    out = []
    for perm, q in group:
        if image(perm, ring) != ring_set:
            continue
        l_img, r_img = image(perm, left), image(perm, right)
        if (l_img, r_img) == tri:
            out.append((perm, q, False))
        elif (l_img, r_img) == tri[::-1]:
            out.append((perm, q, True))
    return out


def ring_shift(perm, ring: list[Cable]) -> str:
    """How a symmetry moves the ring cables in cycle order: 'k -> k+s' or 'k -> s-k'."""
    index = [ring.index(c) for c in (tuple(sorted((perm[a], perm[b]))) for a, b in ring)]
    for s in range(6):
        if index == [(k + s) % 6 for k in range(6)]:
            return f"k -> k+{s}"
        if index == [(s - k) % 6 for k in range(6)]:
            return f"k -> {s}-k"
    raise AssertionError(index)


def faces(nodes: np.ndarray) -> list[tuple[int, int, int]]:
    return sorted(tuple(sorted(int(v) for v in s)) for s in ConvexHull(nodes).simplices)


def face_label(face, cables: set[Cable], ring, left, right) -> str:
    edges = [tuple(sorted(e)) for e in itertools.combinations(face, 2)]
    if set(edges) in (set(left), set(right)):
        return "actuated triangle (left or right)"
    n_cable = sum(e in cables for e in edges)
    n_ring = sum(e in set(ring) for e in edges)
    shape = "closed triangle" if n_cable == 3 else "open face (2 cables + a rod-pair gap)"
    return f"{shape}, {n_ring} ring cable(s)"


def face_orbits(group_act, face_list, labels):
    """Orbits of the faces under the actuated group, each with its face-stabiliser."""
    seen, orbits = set(), []
    for f in face_list:
        if f in seen:
            continue
        orbit = sorted({tuple(sorted(perm[v] for v in f)) for perm, _, _ in group_act})
        seen.update(orbit)
        stab = [kind(q) for perm, q, _ in group_act if tuple(sorted(perm[v] for v in f)) == f]
        orbits.append(
            {
                "faces": [list(o) for o in orbit],
                "type": labels[f],
                "stabiliser_on_floor": stab,
                "vertical_mirror": "mirror" in stab,
            }
        )
    return orbits


def closed_triangles(cables: set[Cable]) -> list[tuple[int, int, int]]:
    nodes = sorted({v for c in cables for v in c})
    return [
        t
        for t in itertools.combinations(nodes, 3)
        if all(e in cables for e in itertools.combinations(t, 2))
    ]


def rings_for(pair, triangles) -> list[list[Cable]]:
    """Every 6-cycle taking one cable from each closed triangle not in `pair`."""
    others = [t for t in triangles if t not in pair]
    rings = []
    for choice in itertools.product(*[list(itertools.combinations(t, 2)) for t in others]):
        adjacency: dict[int, list[int]] = {}
        for a, b in choice:
            adjacency.setdefault(a, []).append(b)
            adjacency.setdefault(b, []).append(a)
        if len(adjacency) != 6 or any(len(v) != 2 for v in adjacency.values()):
            continue
        cycle = [choice[0][0], choice[0][1]]
        while len(cycle) < 6:
            cycle.append(next(v for v in adjacency[cycle[-1]] if v != cycle[-2]))
        if cycle[0] in adjacency[cycle[-1]]:
            rings.append([tuple(sorted((cycle[k], cycle[(k + 1) % 6]))) for k in range(6)])
    return rings


def every_face_covered(face_list, ring, left, right) -> bool:
    actuated = set(ring) | set(left) | set(right)
    return all(
        any(tuple(sorted(e)) in actuated for e in itertools.combinations(f, 2)) for f in face_list
    )


def congruent(group, model_pattern, ring, left, right, proper: bool) -> bool:
    """Does an isometry of the 6-bar (a rotation if `proper`) map the model's actuated pattern
    (ring, left, right) onto this one (triangles in either order)?"""
    m_ring, m_left, m_right = model_pattern
    for perm, q in group:
        if proper and np.linalg.det(q) < 0:
            continue
        if image(perm, m_ring) == set(ring) and {
            frozenset(image(perm, m_left)),
            frozenset(image(perm, m_right)),
        } == {frozenset(left), frozenset(right)}:
            return True
    return False


def alternatives(nodes, group, cables, face_list, model_pattern) -> list[dict]:
    """Every triangle pair x ring: order of its group, and whether any face has a mirror."""
    triangles = closed_triangles(cables)
    rows = []
    for pair in itertools.combinations(triangles, 2):
        left, right = (list(itertools.combinations(t, 2)) for t in pair)
        antipodal = np.allclose(nodes[list(pair[0])].sum(0), -nodes[list(pair[1])].sum(0))
        for ring in rings_for(pair, triangles):
            act = actuated_group(group, ring, left, right)
            mirror_faces = [
                f
                for f in face_list
                if any(
                    kind(q) == "mirror"
                    for perm, q, _ in act
                    if tuple(sorted(perm[v] for v in f)) == f
                )
            ]
            rows.append(
                {
                    "triangles": [list(t) for t in pair],
                    "antipodal": bool(antipodal),
                    "ring": [list(c) for c in ring],
                    "every_face_actuated": every_face_covered(face_list, ring, left, right),
                    "rotation_of_the_model": congruent(
                        group, model_pattern, ring, left, right, proper=True
                    ),
                    "group_order": len(act),
                    "group": sorted(kind(q) for _, q, _ in act),
                    "faces_with_vertical_mirror": len(mirror_faces),
                }
            )
    return rows


def resting_face(face_list) -> tuple[int, int, int]:
    """The face the model starts on: the three lowest nodes of the placed body."""
    placed, _ = world_nodes()
    return tuple(sorted(int(v) for v in np.argsort(placed[:, 2])[:3]))


def analyse() -> dict:
    nodes = node_positions(ROD_LENGTH_M)
    topo = cable_topology(nodes)
    ring, left, right = topo["ring"], topo["left"], topo["right"]
    cables = {c for role in topo.values() for c in role}
    group = isometries(nodes)
    for perm, _ in group:
        assert image(perm, cables) == cables  # every isometry keeps the cable pattern
    act = actuated_group(group, ring, left, right)
    face_list = faces(nodes)
    labels = {f: face_label(f, cables, ring, left, right) for f in face_list}
    rest = resting_face(face_list)
    centre_inverse = [int(np.argmin(np.linalg.norm(nodes + p, axis=1))) for p in nodes]
    antipode = tuple(sorted(centre_inverse[v] for v in rest))
    actuators = [f"ring{k}" for k in range(6)] + [f"left{k}" for k in range(3)]
    actuators += [f"right{k}" for k in range(3)]
    by_cable = dict(zip(ring + left + right, actuators))
    elements = []
    for perm, q, swaps in act:
        mapping = {by_cable[c]: by_cable[tuple(sorted((perm[c[0]], perm[c[1]])))] for c in by_cable}
        elements.append(
            {
                "kind": kind(q),
                "det": round(float(np.linalg.det(q))),
                "swaps_left_right": swaps,
                "ring": ring_shift(perm, ring),
                "actuators": mapping,
            }
        )
    return {
        "full_structure_group": {
            "order": len(group),
            "elements": sorted(kind(q) for _, q in group),
        },
        "actuated_group": {"order": len(act), "elements": elements},
        "face_orbits": face_orbits(act, face_list, labels),
        "resting_face": {"nodes": list(rest), "type": labels[rest]},
        "antipodal_face": {"nodes": list(antipode), "type": labels[antipode]},
        "alternatives": alternatives(nodes, group, cables, face_list, (ring, left, right)),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path(__file__).with_name("symmetry.json"))
    args = parser.parse_args()
    result = analyse()
    args.out.write_text(json.dumps(result, indent=1) + "\n")
    g, a = result["full_structure_group"], result["actuated_group"]
    print(f"6-bar with all 24 cables: {g['order']} isometries")
    print(f"actuated structure (ring + triangles): {a['order']} isometries")
    for e in a["elements"]:
        print(f"  {e['kind']:<18} swaps left/right: {e['swaps_left_right']!s:<5} ring {e['ring']}")
    for o in result["face_orbits"]:
        print(f"faces {len(o['faces']):>2} x {o['type']}: on the floor {o['stabiliser_on_floor']}")
    print(f"model rests on {result['resting_face']}; the face on top: {result['antipodal_face']}")
    alt = result["alternatives"]
    covered = [r for r in alt if r["every_face_actuated"]]
    print(
        f"{len(alt)} ring-and-two-triangles patterns ({len(covered)} with every face actuated);"
        f" with a vertical mirror on some face: "
        f"{sum(r['faces_with_vertical_mirror'] > 0 for r in alt)}"
        f" (every face actuated: {sum(r['faces_with_vertical_mirror'] > 0 for r in covered)})"
    )
    print(
        "patterns with every face actuated: triangles antipodal in"
        f" {sum(r['antipodal'] for r in covered)}, a rotation of the model's in"
        f" {sum(r['rotation_of_the_model'] for r in covered)}, rings per triangle pair:"
        f" {len(covered) / max(1, len({str(r['triangles']) for r in covered})):g}"
    )
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
