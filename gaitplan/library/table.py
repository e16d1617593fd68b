"""A library as the table `gaitplan show` and `gaitplan build-library` print, one row per bin."""

from __future__ import annotations

from gaitplan.library.format import GaitLibrary
from gaitplan.robots.spec import cell_label


def library_header(lib: GaitLibrary, source: str) -> str:
    """One line: robot, model, bins filled, how the library was made and its schema version."""
    p, s = lib.provenance, lib.switch
    switches = "no switch table" if s is None else f"switch table from {s.n_simulated} primitives"
    return (
        f"{source}: robot {lib.robot} (model {lib.model_hash}), {len(lib.gaits)}/{lib.n_bins} "
        f"bins; method {p.method}, seed {p.seed}, {p.evaluations_used}/{p.budget} evaluations, "
        f"{p.wall_time_s:.0f} s, gaitplan {p.gaitplan_version}; schema {lib.schema_version}, "
        f"{switches}"
    )


def library_table(lib: GaitLibrary) -> str:
    """Bin, yaw range, velocity, yaw rate, expected transition, evaluations and parameters."""
    gaits = {g.bin: g for g in lib.gaits}
    width = 16 if not lib.speed_bin_edges_m_s else 34
    lines = [
        f"{'bin':>3} {'yaw range deg/s' if width == 16 else 'cell':>{width}} {'v m/s':>6} {'yaw deg/s':>9} {'dx m':>6} "
        f"{'dy m':>6} {'dth rad':>7} {'evals':>5}  params ({', '.join(lib.param_names)})"
    ]
    for k in range(lib.n_bins):
        cell = cell_label(lib.bin_edges_deg_s, lib.speed_bin_edges_m_s, k)
        cell = cell.removesuffix(" deg/s") if width == 16 else cell
        g = gaits.get(k)
        if g is None:
            lines.append(f"{k:>3} {cell:>{width}} {'-':>6}")
            continue
        t = g.transition
        lines.append(
            f"{k:>3} {cell:>{width}} {g.forward_velocity_m_s:6.3f} "
            f"{g.yaw_rate_deg_s:9.2f} {t.dx_m:6.3f} {t.dy_m:6.3f} {t.dtheta_rad:7.3f} "
            f"{g.n_evaluations:5d}  {' '.join(f'{v:.3g}' for v in g.params)}"
        )
    return "\n".join(lines)
