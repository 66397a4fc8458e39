<mujoco model="occluder">
  <!-- A low bench for the occluded green-box scenario: a grey board 30 x 20 cm, 1.2 cm thick, on two legs,
       its top 12 cm above the floor. A static body kept far outside the workspace (-6, 6) until a scenario
       with `occluder: {present: true}` places it over part of the box (body_pos + mj_forward). -->
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>
  <asset>
    <material name="occluder_mat" rgba="0.55 0.55 0.58 1" specular="0.2"/>
  </asset>
  <worldbody>
    <body name="occluder" pos="-6 6 0">
      <geom name="occluder_board" type="box" pos="0 0 0.114" size="0.15 0.10 0.006" material="occluder_mat" contype="0" conaffinity="0"/>
      <geom name="occluder_leg_0" type="box" pos="-0.14 0 0.054" size="0.008 0.09 0.054" material="occluder_mat" contype="0" conaffinity="0"/>
      <geom name="occluder_leg_1" type="box" pos="0.14 0 0.054" size="0.008 0.09 0.054" material="occluder_mat" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
</mujoco>
