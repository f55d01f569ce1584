<!-- Included by features.xml: default classes and an arm with a ball shoulder. -->
<mujoco>
  <default>
    <default class="limb">
      <geom type="capsule" size="0.03" density="900"/>
      <joint damping="0.5" axis="0 1 0"/>
      <default class="stiff">
        <joint damping="3"/>
      </default>
    </default>
  </default>
</mujoco>
