"""A tensegrity's rods and cables in world coordinates over an executed run, for the recording.

Derived from the MuJoCo model and the recorded body poses only (`Execution.body_pos`,
`Execution.body_quat`): a site or geom is fixed in its body's frame, so its world position at a
sample is the body's position plus the body's rotation applied to the local offset. The cables
are the model's spatial tendons whose every point is a site on a recorded body (site-to-site
segments; a tendon that wraps a geom or runs over a pulley is not drawn); the rods are the
capsule and cylinder geoms of the bodies those cables attach to. A robot without such tendons
(snake7) has no structure to draw.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
from scipy.spatial.transform import Rotation

from gaitplan.evaluate.simulator import ROD_GEOM_TYPES


@dataclass(frozen=True)
class Structure:
    """Rods and cables over the run's samples. `rod_ends` ``(n, n_rods, 2, 3)`` m (the two end
    points of each rod's axis), `rod_radius_m` ``(n_rods,)``, `rod_rgb` ``(n_rods, 3)`` uint8;
    `cable_points` one ``(n, k, 3)`` array per cable (its k ≥ 2 sites in order, m),
    `cable_width_m` ``(n_cables,)``, `cable_rgb` ``(n_cables, 3)`` uint8; names in model order."""

    rod_names: tuple[str, ...]
    rod_bodies: tuple[str, ...]  # the bodies holding the rods (the ones the cables join)
    rod_ends: np.ndarray
    rod_radius_m: np.ndarray
    rod_rgb: np.ndarray
    cable_names: tuple[str, ...]
    cable_points: tuple[np.ndarray, ...]
    cable_width_m: np.ndarray
    cable_rgb: np.ndarray


def structure_of(
    model: mujoco.MjModel,
    body_names: tuple[str, ...],
    body_pos: np.ndarray,
    body_quat: np.ndarray,
) -> Structure | None:
    """The rods and cables at every sample of `body_pos` ``(n, n_bodies, 3)`` m and `body_quat`
    ``(n, n_bodies, 4)`` wxyz (bodies in `body_names` order); None without site-to-site cables."""
    column = {model.body(name).id: j for j, name in enumerate(body_names)}
    tendons = [t for t in range(model.ntendon) if _sites_of(model, t, column) is not None]
    if not tendons:
        return None
    n, n_bodies = body_pos.shape[:2]
    rotations = Rotation.from_quat(body_quat.reshape(-1, 4)[:, [1, 2, 3, 0]])
    matrices = rotations.as_matrix().reshape(n, n_bodies, 3, 3)

    def world(body_id: int, local: np.ndarray) -> np.ndarray:
        """``(n, 3)`` world positions of a point fixed at `local` in the body's frame."""
        j = column[body_id]
        return body_pos[:, j] + matrices[:, j] @ local

    cable_points = tuple(
        np.stack([world(model.site_bodyid[s], model.site_pos[s]) for s in _sites_of(model, t, column)], axis=1)
        for t in tendons
    )  # fmt: skip
    attached = sorted({model.site_bodyid[s] for t in tendons for s in _sites_of(model, t, column)})
    rods = [
        g
        for g in range(model.ngeom)
        if model.geom_bodyid[g] in attached and int(model.geom_type[g]) in ROD_GEOM_TYPES
    ]
    rod_ends = np.empty((n, len(rods), 2, 3))
    for i, g in enumerate(rods):
        axis = np.empty(9)
        mujoco.mju_quat2Mat(axis, model.geom_quat[g])
        half = model.geom_size[g][1] * axis.reshape(3, 3)[:, 2]
        body = model.geom_bodyid[g]
        rod_ends[:, i, 0] = world(body, model.geom_pos[g] - half)
        rod_ends[:, i, 1] = world(body, model.geom_pos[g] + half)
    return Structure(
        rod_names=tuple(model.geom(g).name or f"geom{g}" for g in rods),
        rod_bodies=tuple(model.body(b).name for b in attached),
        rod_ends=rod_ends,
        rod_radius_m=np.array([model.geom_size[g][0] for g in rods]),
        rod_rgb=_rgb(model.geom_rgba[rods]),
        cable_names=tuple(model.tendon(t).name or f"tendon{t}" for t in tendons),
        cable_points=cable_points,
        cable_width_m=np.array([model.tendon_width[t] for t in tendons]),
        cable_rgb=_rgb(model.tendon_rgba[tendons]),
    )


def _sites_of(model: mujoco.MjModel, tendon: int, column: dict[int, int]) -> list[int] | None:
    """The tendon's site ids in path order if it is site-to-site on recorded bodies, else None."""
    start, count = model.tendon_adr[tendon], model.tendon_num[tendon]
    kinds = model.wrap_type[start : start + count]
    sites = [int(s) for s in model.wrap_objid[start : start + count]]
    if count < 2 or any(int(k) != int(mujoco.mjtWrap.mjWRAP_SITE) for k in kinds):
        return None
    if any(model.site_bodyid[s] not in column for s in sites):
        return None
    return sites


def _rgb(rgba: np.ndarray) -> np.ndarray:
    return (np.asarray(rgba)[:, :3] * 255).round().astype(np.uint8)
