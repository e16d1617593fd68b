<!-- A hexapod after the robot of Cully et al. 2015 (Nature 521:503) and Chatzilygeroudis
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
    <body name="torso" pos="0 0 0.1200">
      <freejoint name="root"/>
      <geom name="torso" type="box" size="0.12 0.0595 0.02" mass="0.6186" rgba="0.2 0.3 0.5 1"/>
      <geom name="torso_mid" type="box" size="0.0400 0.0875 0.02" mass="0.4124" rgba="0.2 0.3 0.5 1"/>
      <body name="lf_coxa" pos="0.1200 0.0595 0" euler="0 0 1.270796">
        <joint name="lf_hip" type="hinge" axis="0 0 1" range="-0.8 0.8"/>
        <geom name="lf_coxa" type="capsule" fromto="0 0 0 0.06 0 0" size="0.012" mass="0.072"/>
        <body name="lf_femur" pos="0.06 0 0">
          <joint name="lf_knee" type="hinge" axis="0 -1 0" range="-1.2 1.2"/>
          <geom name="lf_femur" type="capsule" fromto="0 0 0 0.085 0 0" size="0.012" mass="0.072"/>
          <body name="lf_tibia" pos="0.085 0 0">
            <joint name="lf_ankle" type="hinge" axis="0 -1 0" range="-1.2 1.2"/>
            <geom name="lf_tibia" type="capsule" fromto="0 0 0 0 0 -0.095" size="0.012" mass="0.072"/>
            <geom name="lf_foot" type="sphere" pos="0 0 -0.095" size="0.015" mass="0.01"/>
          </body>
        </body>
      </body>
      <body name="lm_coxa" pos="0.0000 0.0995 0" euler="0 0 1.570796">
        <joint name="lm_hip" type="hinge" axis="0 0 1" range="-0.8 0.8"/>
        <geom name="lm_coxa" type="capsule" fromto="0 0 0 0.06 0 0" size="0.012" mass="0.072"/>
        <body name="lm_femur" pos="0.06 0 0">
          <joint name="lm_knee" type="hinge" axis="0 -1 0" range="-1.2 1.2"/>
          <geom name="lm_femur" type="capsule" fromto="0 0 0 0.085 0 0" size="0.012" mass="0.072"/>
          <body name="lm_tibia" pos="0.085 0 0">
            <joint name="lm_ankle" type="hinge" axis="0 -1 0" range="-1.2 1.2"/>
            <geom name="lm_tibia" type="capsule" fromto="0 0 0 0 0 -0.095" size="0.012" mass="0.072"/>
            <geom name="lm_foot" type="sphere" pos="0 0 -0.095" size="0.015" mass="0.01"/>
          </body>
        </body>
      </body>
      <body name="lb_coxa" pos="-0.1200 0.0595 0" euler="0 0 1.870796">
        <joint name="lb_hip" type="hinge" axis="0 0 1" range="-0.8 0.8"/>
        <geom name="lb_coxa" type="capsule" fromto="0 0 0 0.06 0 0" size="0.012" mass="0.072"/>
        <body name="lb_femur" pos="0.06 0 0">
          <joint name="lb_knee" type="hinge" axis="0 -1 0" range="-1.2 1.2"/>
          <geom name="lb_femur" type="capsule" fromto="0 0 0 0.085 0 0" size="0.012" mass="0.072"/>
          <body name="lb_tibia" pos="0.085 0 0">
            <joint name="lb_ankle" type="hinge" axis="0 -1 0" range="-1.2 1.2"/>
            <geom name="lb_tibia" type="capsule" fromto="0 0 0 0 0 -0.095" size="0.012" mass="0.072"/>
            <geom name="lb_foot" type="sphere" pos="0 0 -0.095" size="0.015" mass="0.01"/>
          </body>
        </body>
      </body>
      <body name="rf_coxa" pos="0.1200 -0.0595 0" euler="0 0 -1.270796">
        <joint name="rf_hip" type="hinge" axis="0 0 1" range="-0.8 0.8"/>
        <geom name="rf_coxa" type="capsule" fromto="0 0 0 0.06 0 0" size="0.012" mass="0.072"/>
        <body name="rf_femur" pos="0.06 0 0">
          <joint name="rf_knee" type="hinge" axis="0 -1 0" range="-1.2 1.2"/>
          <geom name="rf_femur" type="capsule" fromto="0 0 0 0.085 0 0" size="0.012" mass="0.072"/>
          <body name="rf_tibia" pos="0.085 0 0">
            <joint name="rf_ankle" type="hinge" axis="0 -1 0" range="-1.2 1.2"/>
            <geom name="rf_tibia" type="capsule" fromto="0 0 0 0 0 -0.095" size="0.012" mass="0.072"/>
            <geom name="rf_foot" type="sphere" pos="0 0 -0.095" size="0.015" mass="0.01"/>
          </body>
        </body>
      </body>
      <body name="rm_coxa" pos="0.0000 -0.0995 0" euler="0 0 -1.570796">
        <joint name="rm_hip" type="hinge" axis="0 0 1" range="-0.8 0.8"/>
        <geom name="rm_coxa" type="capsule" fromto="0 0 0 0.06 0 0" size="0.012" mass="0.072"/>
        <body name="rm_femur" pos="0.06 0 0">
          <joint name="rm_knee" type="hinge" axis="0 -1 0" range="-1.2 1.2"/>
          <geom name="rm_femur" type="capsule" fromto="0 0 0 0.085 0 0" size="0.012" mass="0.072"/>
          <body name="rm_tibia" pos="0.085 0 0">
            <joint name="rm_ankle" type="hinge" axis="0 -1 0" range="-1.2 1.2"/>
            <geom name="rm_tibia" type="capsule" fromto="0 0 0 0 0 -0.095" size="0.012" mass="0.072"/>
            <geom name="rm_foot" type="sphere" pos="0 0 -0.095" size="0.015" mass="0.01"/>
          </body>
        </body>
      </body>
      <body name="rb_coxa" pos="-0.1200 -0.0595 0" euler="0 0 -1.870796">
        <joint name="rb_hip" type="hinge" axis="0 0 1" range="-0.8 0.8"/>
        <geom name="rb_coxa" type="capsule" fromto="0 0 0 0.06 0 0" size="0.012" mass="0.072"/>
        <body name="rb_femur" pos="0.06 0 0">
          <joint name="rb_knee" type="hinge" axis="0 -1 0" range="-1.2 1.2"/>
          <geom name="rb_femur" type="capsule" fromto="0 0 0 0.085 0 0" size="0.012" mass="0.072"/>
          <body name="rb_tibia" pos="0.085 0 0">
            <joint name="rb_ankle" type="hinge" axis="0 -1 0" range="-1.2 1.2"/>
            <geom name="rb_tibia" type="capsule" fromto="0 0 0 0 0 -0.095" size="0.012" mass="0.072"/>
            <geom name="rb_foot" type="sphere" pos="0 0 -0.095" size="0.015" mass="0.01"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="lf_hip" joint="lf_hip" kp="8.0" kv="0.15" forcerange="-2.5 2.5" ctrlrange="-1.2 1.2"/>
    <position name="lf_knee" joint="lf_knee" kp="8.0" kv="0.15" forcerange="-2.5 2.5" ctrlrange="-1.2 1.2"/>
    <position name="lf_ankle" joint="lf_ankle" kp="8.0" kv="0.15" forcerange="-2.5 2.5" ctrlrange="-1.2 1.2"/>
    <position name="lm_hip" joint="lm_hip" kp="8.0" kv="0.15" forcerange="-2.5 2.5" ctrlrange="-1.2 1.2"/>
    <position name="lm_knee" joint="lm_knee" kp="8.0" kv="0.15" forcerange="-2.5 2.5" ctrlrange="-1.2 1.2"/>
    <position name="lm_ankle" joint="lm_ankle" kp="8.0" kv="0.15" forcerange="-2.5 2.5" ctrlrange="-1.2 1.2"/>
    <position name="lb_hip" joint="lb_hip" kp="8.0" kv="0.15" forcerange="-2.5 2.5" ctrlrange="-1.2 1.2"/>
    <position name="lb_knee" joint="lb_knee" kp="8.0" kv="0.15" forcerange="-2.5 2.5" ctrlrange="-1.2 1.2"/>
    <position name="lb_ankle" joint="lb_ankle" kp="8.0" kv="0.15" forcerange="-2.5 2.5" ctrlrange="-1.2 1.2"/>
    <position name="rf_hip" joint="rf_hip" kp="8.0" kv="0.15" forcerange="-2.5 2.5" ctrlrange="-1.2 1.2"/>
    <position name="rf_knee" joint="rf_knee" kp="8.0" kv="0.15" forcerange="-2.5 2.5" ctrlrange="-1.2 1.2"/>
    <position name="rf_ankle" joint="rf_ankle" kp="8.0" kv="0.15" forcerange="-2.5 2.5" ctrlrange="-1.2 1.2"/>
    <position name="rm_hip" joint="rm_hip" kp="8.0" kv="0.15" forcerange="-2.5 2.5" ctrlrange="-1.2 1.2"/>
    <position name="rm_knee" joint="rm_knee" kp="8.0" kv="0.15" forcerange="-2.5 2.5" ctrlrange="-1.2 1.2"/>
    <position name="rm_ankle" joint="rm_ankle" kp="8.0" kv="0.15" forcerange="-2.5 2.5" ctrlrange="-1.2 1.2"/>
    <position name="rb_hip" joint="rb_hip" kp="8.0" kv="0.15" forcerange="-2.5 2.5" ctrlrange="-1.2 1.2"/>
    <position name="rb_knee" joint="rb_knee" kp="8.0" kv="0.15" forcerange="-2.5 2.5" ctrlrange="-1.2 1.2"/>
    <position name="rb_ankle" joint="rb_ankle" kp="8.0" kv="0.15" forcerange="-2.5 2.5" ctrlrange="-1.2 1.2"/>
  </actuator>
  <sensor>
    <framepos name="com_torso" objtype="body" objname="torso"/>
    <framexaxis name="xaxis_torso" objtype="xbody" objname="torso"/>
    <framezaxis name="up_torso" objtype="xbody" objname="torso"/>
  </sensor>
</mujoco>
