"""A robot's spec as the text `gaitplan robots` prints."""

from __future__ import annotations

from gaitplan.robots.spec import RobotSpec


def describe(spec: RobotSpec) -> str:
    """Actuators, reference point, heading, CPG parameters, bins, thresholds and timing."""
    d = spec.to_dict()
    lines = [
        f"{d['name']}: {d['description']}",
        f"  cpg: {d['cpg']}   actuators: {', '.join(d['actuators'])}",
        f"  reference point: {d['reference_point']}",
        f"  heading: {d['heading']}",
        "  parameters:",
    ]
    for p in d["params"]:
        lines.append(
            f"    {p['name']:<10} [{p['low']:g}, {p['high']:g}] {p['unit']:<4} "
            f"default {p['default']:.4g}  {p['doc']}"
        )
    edges = ", ".join(f"{e:g}" for e in d["yaw_rate_bin_edges_deg_s"])
    st = d["stability"]
    lines += [
        f"  yaw-rate bins ({d['n_bins']}), edges deg/s: {edges}",
        f"  stable: forward velocity >= {st['min_forward_velocity_m_s']} m/s, yaw rate within "
        f"±{st['max_yaw_rate_deviation_deg_s']} deg/s, up axis z >= {st['min_up_z']}",
        f"  settle {d['settle_duration_s']} s, measure {d['measure_duration_s']} s, "
        f"primitive {d['primitive_duration_s']} s",
    ]
    return "\n".join(lines)
