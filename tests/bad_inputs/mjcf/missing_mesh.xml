<mujoco model="bad">
  <asset>
    <mesh name="foot" file="no_such_foot.stl"/>
  </asset>
  <worldbody>
    <body name="pelvis" pos="0 0 1">
      <freejoint name="root"/>
      <geom type="sphere" size="0.1"/>
      <body name="foot">
        <joint name="ankle"/>
        <geom type="mesh" mesh="foot"/>
      </body>
    </body>
  </worldbody>
</mujoco>
