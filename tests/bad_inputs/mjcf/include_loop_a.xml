<mujoco model="a">
  <include file="include_loop_b.xml"/>
</mujoco>
