# Gymnasium's Swimmer (gymnasium/envs/mujoco/assets/swimmer.xml, MIT licence), read from the
# installed `gymnasium` package (pip install 'gaitplan[ant]'), never copied. README.md next to
# this file says what was chosen and why.
#
# The Swimmer: three 1 m capsules (torso, mid, back; radius 0.1 m) in a viscous fluid (density
# 4000, viscosity 0.1), joined by two yaw hinges (motor1_rot, motor2_rot, ±100°) driven by torque
# motors (gear 150, ctrl in [-1, 1]). Its root is planar: slide x (slider1), slide y (slider2)
# and a yaw hinge (free_body_rot) on the torso. Forward is the torso's +x axis (what Gymnasium
# rewards). Its geoms have contype = conaffinity = 0: nothing collides with them by default;
# the planner's obstacles are made to collide with every robot geom whatever its bits.
name: swimmer
description: "Gymnasium's MuJoCo Swimmer: 3 capsules in a viscous fluid, planar root, 2 yaw joints on torque motors driven as PD servos"
mjcf:
  package: gymnasium
  resource: envs/mujoco/assets/swimmer.xml
integrator: RK4  # swimmer.xml's own (RK4, 10 ms)
actuators: [motor1_rot, motor2_rot]
# The CPG gives joint angles, so each motor becomes a PD servo τ = kp (q* − q) − kd q̇, clipped
# to the motor's own ±150 N·m; the setpoint is limited to the joint's ±100°.
drive:
  kind: pd-on-torque-motors
  kp_N_m_rad: 100.0
  kd_N_m_s_rad: 10.0
model_edits:
  name_actuators_after_joints: true  # swimmer.xml's <motor>s have no names: each takes its joint's
  add_reference_sensors: true  # framepos com_B, framexaxis xaxis_B, framezaxis up_B of each body
reference_bodies: [torso, mid, back]
reference_point: "mass-weighted mean of the three capsules' body origins (the middle of the chain when straight)"
heading: "direction of the sum of the three bodies' x axes, projected on the floor"
cpg:
  kind: phase-oscillator-network
  # Two oscillators, one per joint, locked `dphi` apart: a travelling wave along the body.
  # Setpoint of joint k: turn + A cos θ_k; `turn` bends both joints the same way (steering).
  network:
    oscillators:
    - {name: j1, frequency_hz: nu, amplitude: A, initial_phase_rad: 0.0}
    - {name: j2, frequency_hz: nu, amplitude: A, initial_phase_rad: -1.5707963267948966}
    couplings:
    - {a: j1, b: j2, phase_bias_rad: dphi}
    outputs:
    - {actuator: motor1_rot, oscillator: j1, offset: turn, gain: 1.0}
    - {actuator: motor2_rot, oscillator: j2, offset: turn, gain: 1.0}
params:
  - name: nu
    unit: Hz
    low: 0.1
    high: 1.5
    default: 0.5
    doc: "frequency of both oscillators"
  - name: A
    unit: rad
    low: 0.0
    high: 1.745
    default: 1.0
    doc: "joint amplitude, up to the joints' range ±1.745 rad (±100°; turn + A beyond it is clipped)"
  - name: dphi
    unit: rad
    low: -3.141592653589793
    high: 3.141592653589793
    default: -1.5707963267948966
    doc: "phase of joint 2 ahead of joint 1; negative sends the wave head to tail"
  - name: turn
    unit: rad
    low: -1.0
    high: 1.0
    default: 0.0
    doc: "constant bend of both joints: steers the swimmer"
yaw_rate_bin_edges_deg_s: [-10.0, -8.0, -6.0, -4.0, -2.0, 0.0, 2.0, 4.0, 6.0, 8.0, 10.0]
stability:
  min_forward_velocity_m_s: 0.02
  max_yaw_rate_deviation_deg_s: 2.0
  min_up_z: -1.0  # planar: it cannot tip
settle_duration_s: 4.0
measure_duration_s: 12.0
primitive_duration_s: 2.0
footprint_radius_m: 1.7
rest_settle_s: 1.0
