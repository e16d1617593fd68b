<!-- snake7: seven identical links on passive wheels, six PD-driven yaw joints, free base.
     Link i is body "link{i}" (link0 = head); joint "j{i}" connects link{i-1} to link{i}.
     Units: metres, kilograms, seconds, radians. -->
<mujoco model="snake7">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.005" integrator="implicitfast" solver="Newton" iterations="50" tolerance="1e-8"/>
  <size memory="4M"/>
  <visual>
    <global offwidth="1280" offheight="960"/>
  </visual>

  <default>
    <default class="link">
      <geom type="box" size="0.07 0.025 0.015" density="1000" rgba="0.85 0.45 0.1 1"
            contype="2" conaffinity="1" friction="0.6 0.005 0.0001"/>
    </default>
    <default class="wheel">
      <geom type="cylinder" size="0.025 0.006" density="500" euler="1.5707963 0 0"
            rgba="0.15 0.15 0.15 1" contype="2" conaffinity="1" condim="3"
            friction="1.0 0.005 0.0001"/>
      <joint type="hinge" axis="0 1 0" damping="0.0002" armature="0.00001"/>
    </default>
    <default class="yaw">
      <joint type="hinge" axis="0 0 1" range="-1.5 1.5" damping="0.02" armature="0.001"/>
    </default>
  </default>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.82 0.82 0.82" rgb2="0.7 0.7 0.7"
             width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="20 20"/>
  </asset>

  <worldbody>
    <light pos="0 0 4" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="50 50 0.1" material="grid" contype="1" conaffinity="3"
          friction="1.0 0.005 0.0001"/>

    <body name="link0" pos="0.45 0 0.025">
      <freejoint name="root"/>
      <geom name="link0" class="link" rgba="0.9 0.2 0.1 1"/>
      <body name="wheel0l" pos="0 0.035 0"><joint name="w0l" class="wheel"/><geom class="wheel"/></body>
      <body name="wheel0r" pos="0 -0.035 0"><joint name="w0r" class="wheel"/><geom class="wheel"/></body>
      <body name="link1" pos="-0.15 0 0">
        <joint name="j1" class="yaw" pos="0.075 0 0"/>
        <geom name="link1" class="link"/>
        <body name="wheel1l" pos="0 0.035 0"><joint name="w1l" class="wheel"/><geom class="wheel"/></body>
        <body name="wheel1r" pos="0 -0.035 0"><joint name="w1r" class="wheel"/><geom class="wheel"/></body>
        <body name="link2" pos="-0.15 0 0">
          <joint name="j2" class="yaw" pos="0.075 0 0"/>
          <geom name="link2" class="link"/>
          <body name="wheel2l" pos="0 0.035 0"><joint name="w2l" class="wheel"/><geom class="wheel"/></body>
          <body name="wheel2r" pos="0 -0.035 0"><joint name="w2r" class="wheel"/><geom class="wheel"/></body>
          <body name="link3" pos="-0.15 0 0">
            <joint name="j3" class="yaw" pos="0.075 0 0"/>
            <geom name="link3" class="link"/>
            <body name="wheel3l" pos="0 0.035 0"><joint name="w3l" class="wheel"/><geom class="wheel"/></body>
            <body name="wheel3r" pos="0 -0.035 0"><joint name="w3r" class="wheel"/><geom class="wheel"/></body>
            <body name="link4" pos="-0.15 0 0">
              <joint name="j4" class="yaw" pos="0.075 0 0"/>
              <geom name="link4" class="link"/>
              <body name="wheel4l" pos="0 0.035 0"><joint name="w4l" class="wheel"/><geom class="wheel"/></body>
              <body name="wheel4r" pos="0 -0.035 0"><joint name="w4r" class="wheel"/><geom class="wheel"/></body>
              <body name="link5" pos="-0.15 0 0">
                <joint name="j5" class="yaw" pos="0.075 0 0"/>
                <geom name="link5" class="link"/>
                <body name="wheel5l" pos="0 0.035 0"><joint name="w5l" class="wheel"/><geom class="wheel"/></body>
                <body name="wheel5r" pos="0 -0.035 0"><joint name="w5r" class="wheel"/><geom class="wheel"/></body>
                <body name="link6" pos="-0.15 0 0">
                  <joint name="j6" class="yaw" pos="0.075 0 0"/>
                  <geom name="link6" class="link"/>
                  <body name="wheel6l" pos="0 0.035 0"><joint name="w6l" class="wheel"/><geom class="wheel"/></body>
                  <body name="wheel6r" pos="0 -0.035 0"><joint name="w6r" class="wheel"/><geom class="wheel"/></body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <position name="j1" joint="j1" kp="8" kv="0.25" forcerange="-4 4"/>
    <position name="j2" joint="j2" kp="8" kv="0.25" forcerange="-4 4"/>
    <position name="j3" joint="j3" kp="8" kv="0.25" forcerange="-4 4"/>
    <position name="j4" joint="j4" kp="8" kv="0.25" forcerange="-4 4"/>
    <position name="j5" joint="j5" kp="8" kv="0.25" forcerange="-4 4"/>
    <position name="j6" joint="j6" kp="8" kv="0.25" forcerange="-4 4"/>
  </actuator>

  <sensor>
    <framepos name="com_link0" objtype="body" objname="link0"/>
    <framepos name="com_link1" objtype="body" objname="link1"/>
    <framepos name="com_link2" objtype="body" objname="link2"/>
    <framepos name="com_link3" objtype="body" objname="link3"/>
    <framepos name="com_link4" objtype="body" objname="link4"/>
    <framepos name="com_link5" objtype="body" objname="link5"/>
    <framepos name="com_link6" objtype="body" objname="link6"/>
    <framexaxis name="xaxis_link0" objtype="xbody" objname="link0"/>
    <framexaxis name="xaxis_link1" objtype="xbody" objname="link1"/>
    <framexaxis name="xaxis_link2" objtype="xbody" objname="link2"/>
    <framexaxis name="xaxis_link3" objtype="xbody" objname="link3"/>
    <framexaxis name="xaxis_link4" objtype="xbody" objname="link4"/>
    <framexaxis name="xaxis_link5" objtype="xbody" objname="link5"/>
    <framexaxis name="xaxis_link6" objtype="xbody" objname="link6"/>
    <framezaxis name="up_link0" objtype="xbody" objname="link0"/>
  </sensor>
</mujoco>
