# A hexapod after the robot of the intelligent trial-and-error and reset-free trial-and-error
# papers (Cully et al., Nature 2015; Chatzilygeroudis et al., IROS 2018): 6 legs x 3 joints, an
# MJCF written here (hexapod.xml, made by make_mjcf.py; dimensions and their sources in README.md).
#
# Legs: lf lm lb (left: front, middle, back), rf rm rb (right). Each leg: a hip (axis z) swings it
# about the vertical, positive moves a left foot backward and a right foot forward; a knee
# (femur pitch) lifts it, positive up; an ankle (tibia pitch), positive swings the foot outward.
# Forward is the torso's +x axis.
name: hexapod
description: "Hexapod of the IT&E papers: 0.24 m body, 6 legs x (hip, knee, ankle) = 18 position servos, tripod CPG"
mjcf: hexapod.xml  # relative to this file
integrator: implicitfast  # hexapod.xml's own
actuators: [lf_hip, lf_knee, lf_ankle, lm_hip, lm_knee, lm_ankle, lb_hip, lb_knee, lb_ankle, rf_hip, rf_knee, rf_ankle, rm_hip, rm_knee, rm_ankle, rb_hip, rb_knee, rb_ankle]
drive:
  kind: position-servos  # hexapod.xml's <position> servos (kp 8 N·m/rad, ±2.5 N·m), unedited
reference_bodies: [torso]
reference_point: "origin of the torso (the centre of its box)"
heading: "direction of the torso's x axis, projected on the floor"
cpg:
  kind: phase-oscillator-network
  # 12 oscillators: a hip and a knee oscillator per leg. The hips lock in anti-phase along each
  # side (lf-lm-lb, rf-rm-rb) and across the front pair (lf-rf): two tripods, {lf, rm, lb} and
  # {rf, lm, rb}, alternate (the tripod gait). Each knee locks `lift_phase` ahead of its hip:
  # with -π/2 the foot is highest in the middle of its forward swing and down while it sweeps
  # backward. Hip setpoint: ±r cos θ (+ is "foot backward" on every leg). Knee setpoint:
  # knee_offset + r cos θ (+ is "foot up"). Ankles hold a constant, ankle_offset (no oscillator).
  network:
    oscillators:
    - {name: lf_hip, frequency_hz: nu, amplitude: A_hip * (1 + steer), initial_phase_rad: 0.0}
    - {name: lf_lift, frequency_hz: nu, amplitude: A_lift, initial_phase_rad: -1.5707963267948966}
    - {name: lm_hip, frequency_hz: nu, amplitude: A_hip * (1 + steer), initial_phase_rad: 3.141592653589793}
    - {name: lm_lift, frequency_hz: nu, amplitude: A_lift, initial_phase_rad: 1.5707963267948966}
    - {name: lb_hip, frequency_hz: nu, amplitude: A_hip * (1 + steer), initial_phase_rad: 0.0}
    - {name: lb_lift, frequency_hz: nu, amplitude: A_lift, initial_phase_rad: -1.5707963267948966}
    - {name: rf_hip, frequency_hz: nu, amplitude: A_hip * (1 - steer), initial_phase_rad: 3.141592653589793}
    - {name: rf_lift, frequency_hz: nu, amplitude: A_lift, initial_phase_rad: 1.5707963267948966}
    - {name: rm_hip, frequency_hz: nu, amplitude: A_hip * (1 - steer), initial_phase_rad: 0.0}
    - {name: rm_lift, frequency_hz: nu, amplitude: A_lift, initial_phase_rad: -1.5707963267948966}
    - {name: rb_hip, frequency_hz: nu, amplitude: A_hip * (1 - steer), initial_phase_rad: 3.141592653589793}
    - {name: rb_lift, frequency_hz: nu, amplitude: A_lift, initial_phase_rad: 1.5707963267948966}
    couplings:
    - {a: lf_hip, b: lf_lift, phase_bias_rad: lift_phase}
    - {a: lm_hip, b: lm_lift, phase_bias_rad: lift_phase}
    - {a: lb_hip, b: lb_lift, phase_bias_rad: lift_phase}
    - {a: rf_hip, b: rf_lift, phase_bias_rad: lift_phase}
    - {a: rm_hip, b: rm_lift, phase_bias_rad: lift_phase}
    - {a: rb_hip, b: rb_lift, phase_bias_rad: lift_phase}
    - {a: lf_hip, b: lm_hip, phase_bias_rad: pi}
    - {a: lm_hip, b: lb_hip, phase_bias_rad: pi}
    - {a: rf_hip, b: rm_hip, phase_bias_rad: pi}
    - {a: rm_hip, b: rb_hip, phase_bias_rad: pi}
    - {a: lf_hip, b: rf_hip, phase_bias_rad: pi}
    outputs:
    - {actuator: lf_hip, oscillator: lf_hip, gain: 1.0}
    - {actuator: lf_knee, oscillator: lf_lift, offset: knee_offset, gain: 1.0}
    - {actuator: lf_ankle, offset: ankle_offset}
    - {actuator: lm_hip, oscillator: lm_hip, gain: 1.0}
    - {actuator: lm_knee, oscillator: lm_lift, offset: knee_offset, gain: 1.0}
    - {actuator: lm_ankle, offset: ankle_offset}
    - {actuator: lb_hip, oscillator: lb_hip, gain: 1.0}
    - {actuator: lb_knee, oscillator: lb_lift, offset: knee_offset, gain: 1.0}
    - {actuator: lb_ankle, offset: ankle_offset}
    - {actuator: rf_hip, oscillator: rf_hip, gain: -1.0}
    - {actuator: rf_knee, oscillator: rf_lift, offset: knee_offset, gain: 1.0}
    - {actuator: rf_ankle, offset: ankle_offset}
    - {actuator: rm_hip, oscillator: rm_hip, gain: -1.0}
    - {actuator: rm_knee, oscillator: rm_lift, offset: knee_offset, gain: 1.0}
    - {actuator: rm_ankle, offset: ankle_offset}
    - {actuator: rb_hip, oscillator: rb_hip, gain: -1.0}
    - {actuator: rb_knee, oscillator: rb_lift, offset: knee_offset, gain: 1.0}
    - {actuator: rb_ankle, offset: ankle_offset}
params:
  - name: nu
    unit: Hz
    low: 0.25
    high: 1.5
    default: 1.0
    doc: "stepping frequency; ≤ 1.5 Hz keeps a 0.6 rad swing under the MX-28's 5.8 rad/s"
  - name: A_hip
    unit: rad
    low: 0.0
    high: 0.6
    default: 0.4
    doc: "hip swing amplitude (the hips' range is ±0.8 rad)"
  - name: A_lift
    unit: rad
    low: 0.0
    high: 0.6
    default: 0.3
    doc: "knee lift amplitude about knee_offset"
  - name: knee_offset
    unit: rad
    low: -0.4
    high: 0.4
    default: 0.0
    doc: "mean knee angle: negative presses the feet down (raises the body)"
  - name: ankle_offset
    unit: rad
    low: -0.4
    high: 0.4
    default: 0.0
    doc: "constant ankle angle: positive sets the feet wider"
  - name: steer
    unit: "1"
    low: -1.0
    high: 1.0
    default: 0.0
    doc: "left/right asymmetry: left hips swing A_hip·(1 + steer), right A_hip·(1 − steer)"
  - name: lift_phase
    unit: rad
    low: -3.141592653589793
    high: 3.141592653589793
    default: -1.5707963267948966
    doc: "phase of each knee ahead of its hip; −π/2 lifts the foot during the forward swing"
yaw_rate_bin_edges_deg_s: [-45.0, -37.5, -30.0, -22.5, -15.0, -7.5, 0.0, 7.5, 15.0, 22.5, 30.0, 37.5, 45.0]
stability:
  min_forward_velocity_m_s: 0.03
  max_yaw_rate_deviation_deg_s: 5.0
  min_up_z: 0.5
settle_duration_s: 1.0
measure_duration_s: 5.0
primitive_duration_s: 1.0
short_primitive_durations_s: [0.24, 0.5]  # also planned with (gaitplan library add-short-primitives)
footprint_radius_m: 0.3
rest_settle_s: 1.0
