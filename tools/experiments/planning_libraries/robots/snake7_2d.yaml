# snake7-2d: snake7 with a 2-D behaviour space (yaw rate x forward speed), for the
# planning_libraries study; otherwise the built-in gaitplan/robots/snake7.yaml unchanged.
# snake7: the thesis' seven-link wheeled snake (§3.1) with its 9-parameter double-chain CPG.
# A built-in robot file; the format is described in the README's "Robots" section.

name: snake7-2d
description: "7 identical 0.15 m links on passive wheels, 6 PD-driven yaw joints, free base"
mjcf:
  package: gaitplan.robots
  resource: snake7.xml
integrator: implicitfast  # checked against the MJCF's <option>
actuators: [j1, j2, j3, j4, j5, j6]
drive:
  kind: position-servos  # the MJCF's own <position> servos, unedited
reference_bodies: [link0, link1, link2, link3, link4, link5, link6]
reference_point: "mass-weighted centre of mass of the 7 links (wheels excluded)"
heading: "direction of the sum of the 7 links' x axes (tail to head), projected on the floor"
cpg:
  kind: snake-double-chain
params:
  - name: nu
    unit: "Hz"
    low: 0.3
    high: 2.0
    default: 1.0
    doc: "oscillation frequency of every oscillator"
  - name: dphi
    unit: "rad"
    low: -1.5707963267948966
    high: 1.5707963267948966
    default: -1.0471975511965976
    doc: "phase lag between neighbouring joints; negative sends the wave head to tail (forward)"
  - name: A_L
    unit: "rad"
    low: 0.0
    high: 0.5
    default: 0.25
    doc: "target amplitude of the left chain"
  - name: A_R
    unit: "rad"
    low: 0.0
    high: 0.5
    default: 0.25
    doc: "target amplitude of the right chain"
  - name: alpha
    unit: "1"
    low: -0.5
    high: 0.5
    default: 0.0
    doc: "amplitude gradient head to tail: joint k gets 1 + alpha·(2k/5 - 1) times the amplitude"
  - name: dphi_grad
    unit: "rad"
    low: -0.5
    high: 0.5
    default: 0.0
    doc: "change of the inter-joint phase lag along the body: lag_k = dphi + dphi_grad·(k - 2)/2"
  - name: bias
    unit: "rad"
    low: -0.2
    high: 0.2
    default: 0.0
    doc: "constant offset added to every joint setpoint"
  - name: lr_phase
    unit: "rad"
    low: -1.0
    high: 1.0
    default: 0.0
    doc: "departure of the left/right chains from anti-phase (0 gives the thesis' limit cycle)"
  - name: head_gain
    unit: "1"
    low: 0.5
    high: 1.5
    default: 1.0
    doc: "extra amplitude factor on the head joint j1"
yaw_rate_bin_edges_deg_s: [-90.0, -78.0, -66.0, -54.0, -42.0, -30.0, -18.0, -6.0, 6.0, 18.0, 30.0, 42.0, 54.0, 66.0, 78.0, 90.0]
# the 2-D behaviour space of tools/experiments/planning_libraries: yaw-rate bins x forward-speed bins
speed_bin_edges_m_s: [0.1, 0.7, 1.6]
stability:
  min_forward_velocity_m_s: 0.1
  max_yaw_rate_deviation_deg_s: 5.0
  min_up_z: 0.5
settle_duration_s: 4.0
measure_duration_s: 12.0
primitive_duration_s: 1.0
short_primitive_durations_s: [0.24, 0.5]  # also planned with (gaitplan library add-short-primitives)
footprint_radius_m: 0.1
