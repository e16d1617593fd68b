# ant-2d: the Ant with a 2-D behaviour space (yaw rate x forward speed), for the
# planning_libraries study; otherwise scenarios/ant/robot.yaml unchanged.
# Gymnasium's Ant (gymnasium/envs/mujoco/assets/ant.xml, MIT licence), read from the installed
# `gymnasium` package (pip install 'gaitplan[ant]'), never copied. A worked example of a robot
# file: the format is described in README.md next to this file and in the top README's "Robots".
#
# The Ant: a 0.25 m sphere torso with four 2-joint legs in an X; the legs point to (±1, ±1).
# Forward is the torso's +x axis (what Gymnasium rewards). Legs, numbered as the MJCF does:
#   1 front-left (+x, +y)   2 back-left (-x, +y)   3 back-right (-x, -y)   4 front-right (+x, -y)
# A hip (axis z, ±30°) swings its leg about the vertical; positive hip angle moves a left foot
# backward and a right foot forward. An ankle bends its lower leg down: |angle| in [30°, 70°],
# positive on legs 1 and 4, negative on legs 2 and 3; a larger |angle| presses the foot down.
name: ant-2d
description: "Gymnasium's MuJoCo Ant: sphere torso, 4 legs x (hip + ankle) = 8 joints, torque motors driven as PD servos"
mjcf:
  package: gymnasium
  resource: envs/mujoco/assets/ant.xml
integrator: RK4  # the MJCF's own (ant.xml: RK4, 10 ms)
actuators: [hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4]
# Ant's actuators are torque motors (gear 150, ctrl in [-1, 1]: up to 150 N·m). The CPG gives
# joint angles, so each motor becomes a PD servo: τ = kp (q* − q) − kd q̇, clipped to the motor's
# own ±150 N·m (torque_limit_N_m not given), setpoint q* limited to the joint's range.
drive:
  kind: pd-on-torque-motors
  kp_N_m_rad: 60.0
  kd_N_m_s_rad: 6.0
# MjSpec edits, all of them (nothing else changes in ant.xml):
model_edits:
  name_actuators_after_joints: true  # ant.xml's <motor>s have no names: each takes its joint's
  add_reference_sensors: true  # framepos com_torso, framexaxis xaxis_torso, framezaxis up_torso
reference_bodies: [torso]
reference_point: "origin of the torso (the centre of its sphere)"
heading: "direction of the torso's x axis, projected on the floor"
cpg:
  kind: phase-oscillator-network
  # 8 oscillators: a hip and an ankle oscillator per leg. The hips form a ring 1-2-3-4-1 locked
  # in anti-phase neighbour to neighbour: diagonal legs (1, 3) and (2, 4) move together (trot).
  # Each ankle locks `ankle_phase` ahead of its hip: with π/2 the foot is down (ankle at its
  # largest |angle|) while the hip sweeps it backward, and up while it swings forward.
  # Hip setpoint: ±r cos θ (sign: + is "foot backward" on every leg). Ankle setpoint:
  # ±(ankle_offset + r cos θ) (sign: + is "foot down").
  network:
    oscillators:
    - {name: hip1, frequency_hz: nu, amplitude: A_hip * (1 + steer), initial_phase_rad: 0.0}
    - {name: ankle1, frequency_hz: nu, amplitude: A_ankle, initial_phase_rad: 1.5707963267948966}
    - {name: hip2, frequency_hz: nu, amplitude: A_hip * (1 + steer), initial_phase_rad: 3.141592653589793}
    - {name: ankle2, frequency_hz: nu, amplitude: A_ankle, initial_phase_rad: 4.71238898038469}
    - {name: hip3, frequency_hz: nu, amplitude: A_hip * (1 - steer), initial_phase_rad: 0.0}
    - {name: ankle3, frequency_hz: nu, amplitude: A_ankle, initial_phase_rad: 1.5707963267948966}
    - {name: hip4, frequency_hz: nu, amplitude: A_hip * (1 - steer), initial_phase_rad: 3.141592653589793}
    - {name: ankle4, frequency_hz: nu, amplitude: A_ankle, initial_phase_rad: 4.71238898038469}
    couplings:
    - {a: hip1, b: ankle1, phase_bias_rad: ankle_phase}
    - {a: hip2, b: ankle2, phase_bias_rad: ankle_phase}
    - {a: hip3, b: ankle3, phase_bias_rad: ankle_phase}
    - {a: hip4, b: ankle4, phase_bias_rad: ankle_phase}
    - {a: hip1, b: hip2, phase_bias_rad: pi}
    - {a: hip2, b: hip3, phase_bias_rad: pi}
    - {a: hip3, b: hip4, phase_bias_rad: pi}
    - {a: hip4, b: hip1, phase_bias_rad: pi}
    outputs:
    - {actuator: hip_1, oscillator: hip1, gain: 1.0}
    - {actuator: ankle_1, oscillator: ankle1, offset: ankle_offset, gain: 1.0}
    - {actuator: hip_2, oscillator: hip2, gain: 1.0}
    - {actuator: ankle_2, oscillator: ankle2, offset: -ankle_offset, gain: -1.0}
    - {actuator: hip_3, oscillator: hip3, gain: -1.0}
    - {actuator: ankle_3, oscillator: ankle3, offset: -ankle_offset, gain: -1.0}
    - {actuator: hip_4, oscillator: hip4, gain: -1.0}
    - {actuator: ankle_4, oscillator: ankle4, offset: ankle_offset, gain: 1.0}
params:
  - name: nu
    unit: Hz
    low: 0.5
    high: 3.0
    default: 1.0
    doc: "stepping frequency of every oscillator"
  - name: A_hip
    unit: rad
    low: 0.0
    high: 0.5
    default: 0.45
    doc: "hip swing amplitude (the hips' range is ±0.52 rad)"
  - name: A_ankle
    unit: rad
    low: 0.0
    high: 0.35
    default: 0.15
    doc: "ankle lift amplitude about ankle_offset"
  - name: ankle_offset
    unit: rad
    low: 0.6
    high: 1.1
    default: 0.85
    doc: "mean |ankle angle|: how far the feet press down (the ankles' range is 0.52-1.22 rad)"
  - name: steer
    unit: "1"
    low: -1.0
    high: 1.0
    default: 0.0
    doc: "left/right asymmetry: left hips swing A_hip·(1 + steer), right A_hip·(1 − steer)"
  - name: ankle_phase
    unit: rad
    low: -3.141592653589793
    high: 3.141592653589793
    default: 1.5707963267948966
    doc: "phase of each ankle ahead of its hip; π/2 puts the foot down during the backward sweep"
yaw_rate_bin_edges_deg_s: [-30.0, -25.0, -20.0, -15.0, -10.0, -5.0, 0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0]
# the 2-D behaviour space of tools/experiments/planning_libraries: yaw-rate bins x forward-speed bins
speed_bin_edges_m_s: [0.1, 0.6, 1.6]
stability:
  min_forward_velocity_m_s: 0.1
  max_yaw_rate_deviation_deg_s: 5.0
  min_up_z: 0.5
settle_duration_s: 2.0
measure_duration_s: 6.0
primitive_duration_s: 1.0
short_primitive_durations_s: [0.24, 0.48]  # also planned with (gaitplan library add-short-primitives)
footprint_radius_m: 0.6
rest_settle_s: 1.0
