"""A robot's spec as the text `gaitplan robots` prints."""

from __future__ import annotations

from gaitplan.robots.spec import RobotSpec


def describe(spec: RobotSpec) -> str:
    """Actuators, reference point, heading, CPG parameters, bins, thresholds and timing."""
    d = spec.to_dict()
    lines = [
        f"{d['name']}: {d['description']}",
        f"  source: {d['source']}"
        + (f" ({d['definition_file']})" if d["source"] != "built-in" else ""),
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
    speed = d.get("speed_bin_edges_m_s")
    st = d["stability"]
    n_yaw = len(d["yaw_rate_bin_edges_deg_s"]) - 1
    lines.append(f"  yaw-rate bins ({n_yaw}), edges deg/s: {edges}")
    if speed:
        lines.append(
            f"  speed bins ({len(speed) - 1}), edges m/s: {', '.join(f'{e:g}' for e in speed)}; "
            f"{d['n_bins']} behaviour cells"
        )
    short = d.get("short_primitive_durations_s")
    lines += [
        *([f"  short primitives: {', '.join(f'{s:g}' for s in short)} s"] if short else []),
        f"  stable: forward velocity >= {st['min_forward_velocity_m_s']} m/s, yaw rate within "
        f"±{st['max_yaw_rate_deviation_deg_s']} deg/s, up axis z >= {st['min_up_z']}",
        f"  settle {d['settle_duration_s']} s, measure {d['measure_duration_s']} s, "
        f"primitive {d['primitive_duration_s']} s",
    ]
    return "\n".join(lines)
