<mujoco model="bad">
  <asset>
    <mesh name="tri" vertex="0 0 0 1 0 0 0 1 0" face="0 1 2"/>
  </asset>
  <worldbody>
    <body name="pelvis" pos="0 0 1">
      <freejoint name="root"/>
      <geom type="sphere" size="0.1"/>
      <body name="foot">
        <joint name="ankle"/>
        <geom type="mesh" mesh="tri"/>
      </body>
    </body>
  </worldbody>
</mujoco>
