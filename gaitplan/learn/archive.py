"""The pyribs archive the quality-diversity methods share (map-elites, cma-mae, bop-elites).

A `GridArchive` with one cell per yaw-rate bin over the unit box; a gait's measure is its yaw
rate's position among the bin edges (`bin_measure`: bin k spans [k, k + 1), so uneven bins
work); `run_seed` derives the seeds of a run's internal generators. pyribs is imported only
when an archive is made (``pip install 'gaitplan[qd]'``, PyPI name `ribs`).
"""

from __future__ import annotations

import numpy as np

from gaitplan.errors import InputError
from gaitplan.robots.spec import RobotSpec

__all__ = ["MUTATION_SIGMA", "bin_measure", "grid_archive", "run_seed"]

MUTATION_SIGMA = 0.1  # of the unit cube


def grid_archive(spec: RobotSpec, method: str, seed: int | None = None, **kwargs):
    """A pyribs `GridArchive` with one cell per yaw-rate bin over the unit box (`kwargs` go to
    it: learning_rate, threshold_min); InputError naming `method` when pyribs is missing."""
    try:
        from ribs.archives import GridArchive
    except ImportError:
        raise InputError(
            f"method {method} needs pyribs: pip install 'gaitplan[qd]' (package `ribs`)"
        ) from None
    return GridArchive(
        solution_dim=spec.n_params,
        dims=[spec.n_bins],
        ranges=[(0.0, float(spec.n_bins))],
        seed=seed,
        **kwargs,
    )


def bin_measure(
    spec: RobotSpec, yaw_rate_deg_s: float, forward_velocity_m_s: float | None = None
) -> float:
    """Position of a yaw rate on the bin axis: bin k spans [k, k + 1); rates outside the bins
    (or not finite) are clipped to the axis. In a 2-D behaviour space the axis runs over the
    cells (i·M + j): a gait in cell k is at k + 0.5, one outside every speed band at its yaw-rate
    bin's first cell."""
    if spec.speed_bin_edges_m_s:
        k = spec.bin_of(yaw_rate_deg_s, forward_velocity_m_s)
        if k is None:
            yaw_bin = spec.bin_of(yaw_rate_deg_s, spec.speed_bin_edges_m_s[0])
            k = 0 if yaw_bin is None else yaw_bin
        return k + 0.5
    edges = np.asarray(spec.yaw_rate_bin_edges_deg_s)
    if not np.isfinite(yaw_rate_deg_s):
        return spec.n_bins / 2
    position = float(np.interp(yaw_rate_deg_s, edges, np.arange(len(edges))))
    return min(position, spec.n_bins - 1e-6)


def run_seed(seed: int, *stream: int) -> int:
    """A 32-bit seed for one of a run's internal generators (`stream` names it)."""
    return int(np.random.SeedSequence([seed, *stream]).generate_state(1)[0])
