<mujoco model="green_distractor">
  <!-- A second green object for the harder green-box scenarios: a plain green tin, 9 cm across and 7 cm tall.
       Its hue passes the box's colour test; its round outline and its texture-free side do not match the box.
       It is a static body kept far outside the workspace (6, 6) until a scenario moves it in (body_pos + mj_forward). -->
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>
  <asset>
    <material name="green_distractor_mat" rgba="0.09 0.55 0.14 1" specular="0.3" shininess="0.3"/>
  </asset>
  <worldbody>
    <body name="green_distractor" pos="6 6 0">
      <geom name="green_distractor_geom" type="cylinder" pos="0 0 0.035" size="0.045 0.035" material="green_distractor_mat"
            contype="1" conaffinity="1"/>
    </body>
  </worldbody>
</mujoco>
