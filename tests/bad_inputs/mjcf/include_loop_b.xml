<mujoco model="b">
  <include file="include_loop_a.xml"/>
</mujoco>
