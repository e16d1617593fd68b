"""snake7: the thesis' seven-link wheeled snake (§3.1) with its 9-parameter double-chain CPG."""

from __future__ import annotations

import math

from gaitplan.robots.spec import ParamSpec, RobotSpec, StabilitySpec

LINKS = tuple(f"link{i}" for i in range(7))

PARAMS = (
    ParamSpec("nu", "Hz", 0.3, 2.0, 1.0, "oscillation frequency of every oscillator"),
    ParamSpec(
        "dphi",
        "rad",
        -math.pi / 2,
        math.pi / 2,
        -math.pi / 3,
        "phase lag between neighbouring joints; negative sends the wave head to tail (forward)",
    ),
    ParamSpec("A_L", "rad", 0.0, 0.5, 0.25, "target amplitude of the left chain"),
    ParamSpec("A_R", "rad", 0.0, 0.5, 0.25, "target amplitude of the right chain"),
    ParamSpec(
        "alpha",
        "1",
        -0.5,
        0.5,
        0.0,
        "amplitude gradient head to tail: joint k gets 1 + alpha·(2k/5 - 1) times the amplitude",
    ),
    ParamSpec(
        "dphi_grad",
        "rad",
        -0.5,
        0.5,
        0.0,
        "change of the inter-joint phase lag along the body: lag_k = dphi + dphi_grad·(k - 2)/2",
    ),
    ParamSpec("bias", "rad", -0.2, 0.2, 0.0, "constant offset added to every joint setpoint"),
    ParamSpec(
        "lr_phase",
        "rad",
        -1.0,
        1.0,
        0.0,
        "departure of the left/right chains from anti-phase (0 gives the thesis' limit cycle)",
    ),
    ParamSpec("head_gain", "1", 0.5, 1.5, 1.0, "extra amplitude factor on the head joint j1"),
)

SNAKE7 = RobotSpec(
    name="snake7",
    description="7 identical 0.15 m links on passive wheels, 6 PD-driven yaw joints, free base",
    mjcf_file="snake7.xml",
    cpg="snake-double-chain",
    actuators=tuple(f"j{i}" for i in range(1, 7)),
    reference_bodies=LINKS,
    reference_point="mass-weighted centre of mass of the 7 links (wheels excluded)",
    heading="direction of the sum of the 7 links' x axes (tail to head), projected on the floor",
    params=PARAMS,
    yaw_rate_bin_edges_deg_s=tuple(float(e) for e in range(-90, 91, 12)),
    stability=StabilitySpec(
        min_forward_velocity_m_s=0.1, max_yaw_rate_deviation_deg_s=5.0, min_up_z=0.5
    ),
    settle_duration_s=4.0,
    measure_duration_s=12.0,
    primitive_duration_s=1.0,
    footprint_radius_m=0.1,
)
