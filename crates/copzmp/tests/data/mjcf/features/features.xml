<!-- copzmp's MJCF feature test: every construct the reader supports, checked against MuJoCo
     (tools/mujoco_mjcf_reference.py). Written for copzmp. -->
<mujoco model="features">
  <compiler angle="degree" eulerseq="zyx" autolimits="true" meshdir="."/>
  <include file="parts.xml"/>
  <option timestep="0.002"/>
  <asset>
    <mesh name="wedge" file="wedge.obj" scale="1 1.5 1"/>
  </asset>
  <default>
    <geom friction="0.8"/>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <body name="static_box" pos="40 0 0.1">
      <geom type="box" size="0.1 0.1 0.1"/>
    </body>
    <body name="torso" pos="0 0 0.9" euler="10 5 0">
      <freejoint name="root"/>
      <geom type="box" size="0.1 0.15 0.2" pos="0 0 0.1" axisangle="0 0 1 15"/>
      <geom type="ellipsoid" size="0.05 0.07 0.09" pos="0 0 0.35" mass="1.2"/>
      <site name="imu" pos="0 0 0.2" xyaxes="0 1 0 -1 0 0"/>
      <frame pos="0 0.1 0" euler="0 0 20" childclass="limb">
        <body name="l_thigh" pos="0 0 -0.1">
          <joint name="l_hip" type="ball" pos="0 0 0.02"/>
          <geom fromto="0 0 0 0 0 -0.35"/>
          <body name="l_shin" pos="0 0 -0.4">
            <joint name="l_knee" class="stiff" ref="-20" pos="0 0 0.02"/>
            <geom type="cylinder" fromto="0 0 0 0.02 0 -0.35" size="0.025"/>
            <body name="l_foot" pos="0 0 -0.4" zaxis="0 0.2 1">
              <joint name="l_ankle_y" pos="0.01 0 0"/>
              <joint name="l_ankle_x" axis="1 0 0" pos="0 0.01 0.005"/>
              <geom type="mesh" mesh="wedge" pos="-0.04 -0.045 -0.04"/>
              <geom type="box" size="0.08 0.04 0.01" pos="0.02 0 -0.04" group="4"/>
              <site name="l_sole" pos="0.02 0 -0.05"/>
            </body>
          </body>
        </body>
      </frame>
      <body name="r_thigh" pos="0 -0.1 -0.1" childclass="limb">
        <joint name="r_hip_z" axis="0 0 1"/>
        <joint name="r_hip_x" axis="1 0 0" pos="0 0 0.01"/>
        <joint name="r_hip_y"/>
        <inertial pos="0 0 -0.17" mass="2.5" diaginertia="0.03 0.028 0.004" quat="0.98 0 0.2 0"/>
        <geom fromto="0 0 0 0 0 -0.35"/>
        <body name="r_shin" pos="0 0 -0.4">
          <joint name="r_knee" ref="-20"/>
          <joint name="r_slide" type="slide" axis="0 0 1" ref="0.01"/>
          <inertial pos="0 0 -0.15" mass="1.6" fullinertia="0.02 0.021 0.003 0.0001 -0.0002 0.0003"/>
          <body name="r_foot" pos="0 0 -0.4">
            <joint name="r_ankle" type="ball"/>
            <geom type="box" size="0.09 0.045 0.02" pos="0.03 0 -0.03"/>
            <geom type="sphere" size="0.02" pos="0.1 0 -0.04"/>
            <body name="r_toe" pos="0.12 0 -0.03">
              <geom type="box" size="0.02 0.04 0.01"/>
              <site name="r_toe_tip" pos="0.02 0 0"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor joint="l_knee" gear="30"/>
    <motor joint="r_knee" gear="30"/>
    <motor joint="r_hip_y" gear="30"/>
    <motor joint="l_ankle_y" gear="10"/>
    <motor joint="r_slide" gear="50"/>
  </actuator>
</mujoco>
