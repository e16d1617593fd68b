"""Writes hexapod.xml next to this file: the hexapod of the README, from the dimensions below.

python scenarios/hexapod/make_mjcf.py   (the XML is committed; rerun after changing a number)
"""

from __future__ import annotations

import math
from pathlib import Path

# body: the pexod hexapod's description (body_length 0.24 m, body_width 0.119 m at the front
# and back, 0.199 m at the middle legs, body_height 0.04 m, body_mass 1.031 kg)
BODY_LENGTH_M = 0.24
BODY_WIDTH_END_M = 0.119
BODY_WIDTH_MID_M = 0.199
BODY_HEIGHT_M = 0.04
BODY_MASS_KG = 1.031
# legs: coxa 0.06 m (the pexod description's leg1_length); femur and tibia chosen here
COXA_M = 0.06
FEMUR_M = 0.085
TIBIA_M = 0.095
LINK_RADIUS_M = 0.012
FOOT_RADIUS_M = 0.015
SERVO_MASS_KG = 0.072  # one Dynamixel MX-28 per joint, the servo of the IT&E hexapod
SERVO_KP_N_M_RAD = 8.0
SERVO_KV_N_M_S_RAD = 0.15
SERVO_TORQUE_N_M = 2.5  # MX-28 stall torque at 12 V
FRONT_SPLAY_RAD = 0.3  # front and back legs point 0.3 rad off sideways (pexod: rpy 0 0 ±0.3)

# (name, hip x, hip y, leg direction in the body frame, rad)
LEGS = [
    ("lf", BODY_LENGTH_M / 2, BODY_WIDTH_END_M / 2, math.pi / 2 - FRONT_SPLAY_RAD),
    ("lm", 0.0, BODY_WIDTH_MID_M / 2, math.pi / 2),
    ("lb", -BODY_LENGTH_M / 2, BODY_WIDTH_END_M / 2, math.pi / 2 + FRONT_SPLAY_RAD),
    ("rf", BODY_LENGTH_M / 2, -BODY_WIDTH_END_M / 2, -math.pi / 2 + FRONT_SPLAY_RAD),
    ("rm", 0.0, -BODY_WIDTH_MID_M / 2, -math.pi / 2),
    ("rb", -BODY_LENGTH_M / 2, -BODY_WIDTH_END_M / 2, -math.pi / 2 - FRONT_SPLAY_RAD),
]


def leg(name: str, x: float, y: float, yaw: float) -> str:
    """One leg: coxa (yaw, axis z), femur (pitch: + lifts it), tibia (pitch: + swings the foot outward)."""
    r = LINK_RADIUS_M
    return f"""
      <body name="{name}_coxa" pos="{x:.4f} {y:.4f} 0" euler="0 0 {yaw:.6f}">
        <joint name="{name}_hip" type="hinge" axis="0 0 1" range="-0.8 0.8"/>
        <geom name="{name}_coxa" type="capsule" fromto="0 0 0 {COXA_M} 0 0" size="{r}" mass="{SERVO_MASS_KG}"/>
        <body name="{name}_femur" pos="{COXA_M} 0 0">
          <joint name="{name}_knee" type="hinge" axis="0 -1 0" range="-1.2 1.2"/>
          <geom name="{name}_femur" type="capsule" fromto="0 0 0 {FEMUR_M} 0 0" size="{r}" mass="{SERVO_MASS_KG}"/>
          <body name="{name}_tibia" pos="{FEMUR_M} 0 0">
            <joint name="{name}_ankle" type="hinge" axis="0 -1 0" range="-1.2 1.2"/>
            <geom name="{name}_tibia" type="capsule" fromto="0 0 0 0 0 {-TIBIA_M}" size="{r}" mass="{SERVO_MASS_KG}"/>
            <geom name="{name}_foot" type="sphere" pos="0 0 {-TIBIA_M}" size="{FOOT_RADIUS_M}" mass="0.01"/>
          </body>
        </body>
      </body>"""


def actuators(name: str) -> str:
    common = (
        f'kp="{SERVO_KP_N_M_RAD}" kv="{SERVO_KV_N_M_S_RAD}" '
        f'forcerange="{-SERVO_TORQUE_N_M} {SERVO_TORQUE_N_M}"'
    )
    return "".join(
        f'\n    <position name="{name}_{j}" joint="{name}_{j}" {common} ctrlrange="-1.2 1.2"/>'
        for j in ("hip", "knee", "ankle")
    )


def main() -> None:
    half_l, half_h = BODY_LENGTH_M / 2, BODY_HEIGHT_M / 2
    stand_z = TIBIA_M + FOOT_RADIUS_M + 0.01
    xml = f"""<!-- A hexapod after the robot of Cully et al. 2015 (Nature 521:503) and Chatzilygeroudis
     et al. 2018 (IROS): written by scenarios/hexapod/make_mjcf.py, dimensions in its README. -->
<mujoco model="hexapod">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.005" integrator="implicitfast"/>
  <default>
    <geom contype="1" conaffinity="1" condim="3" friction="1.0 0.005 0.0001" rgba="0.75 0.6 0.3 1"/>
    <joint damping="0.05" armature="0.005"/>
  </default>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.85 0.85 0.85" rgb2="0.7 0.7 0.7" width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="40 40"/>
  </asset>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="50 50 0.1" material="grid" rgba="1 1 1 1"/>
    <body name="torso" pos="0 0 {stand_z:.4f}">
      <freejoint name="root"/>
      <geom name="torso" type="box" size="{half_l} {BODY_WIDTH_END_M / 2:.4f} {half_h}" mass="{BODY_MASS_KG * 0.6:.4f}" rgba="0.2 0.3 0.5 1"/>
      <geom name="torso_mid" type="box" size="{half_l / 3:.4f} {BODY_WIDTH_MID_M / 2 - LINK_RADIUS_M:.4f} {half_h}" mass="{BODY_MASS_KG * 0.4:.4f}" rgba="0.2 0.3 0.5 1"/>{"".join(leg(*row) for row in LEGS)}
    </body>
  </worldbody>
  <actuator>{"".join(actuators(row[0]) for row in LEGS)}
  </actuator>
  <sensor>
    <framepos name="com_torso" objtype="body" objname="torso"/>
    <framexaxis name="xaxis_torso" objtype="xbody" objname="torso"/>
    <framezaxis name="up_torso" objtype="xbody" objname="torso"/>
  </sensor>
</mujoco>
"""
    (Path(__file__).parent / "hexapod.xml").write_text(xml)


if __name__ == "__main__":
    main()
