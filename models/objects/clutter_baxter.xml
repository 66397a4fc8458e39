<mujoco model="clutter_baxter">
  <!-- Static non-target distractors on the Baxter floor (z = -0.93) around the drawer cabinet. -->
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>
  <default>
    <default class="clutterb">
      <geom contype="1" conaffinity="1" group="0"/>
    </default>
  </default>
  <asset>
    <material name="clutterb_mat_blue" rgba="0.15 0.30 0.70 1" specular="0.3"/>
    <material name="clutterb_mat_red" rgba="0.75 0.15 0.12 1" specular="0.3"/>
    <material name="clutterb_mat_card" rgba="0.70 0.54 0.34 1" specular="0.1"/>
    <material name="clutterb_mat_grey" rgba="0.55 0.58 0.60 1" specular="0.5"/>
  </asset>
  <worldbody>
    <!-- cardboard box left of the cabinet -->
    <body name="drawer_room_clutter_0" pos="1.05 0.62 -0.93" euler="0 0 0.3" childclass="clutterb">
      <geom name="clutter_0_geom" type="box" pos="0 0 0.15" size="0.17 0.13 0.15" material="clutterb_mat_card"/>
    </body>
    <!-- waste bin right of the cabinet -->
    <body name="drawer_room_clutter_1" pos="0.95 -0.52 -0.93" childclass="clutterb">
      <geom name="clutter_1_geom" type="cylinder" pos="0 0 0.18" size="0.12 0.18" material="clutterb_mat_blue"/>
    </body>
    <!-- small red crate on the floor in front -->
    <body name="drawer_room_clutter_2" pos="0.72 0.36 -0.93" euler="0 0 -0.5" childclass="clutterb">
      <geom name="clutter_2_geom" type="box" pos="0 0 0.06" size="0.09 0.07 0.06" material="clutterb_mat_red"/>
    </body>
    <!-- metal stool behind-right -->
    <body name="drawer_room_clutter_3" pos="1.55 -0.50 -0.93" childclass="clutterb">
      <geom name="clutter_3_seat" type="cylinder" pos="0 0 0.45" size="0.16 0.02" material="clutterb_mat_grey"/>
      <geom name="clutter_3_leg" type="cylinder" pos="0 0 0.22" size="0.025 0.22" material="clutterb_mat_grey"/>
      <geom name="clutter_3_foot" type="cylinder" pos="0 0 0.01" size="0.18 0.01" material="clutterb_mat_grey"/>
    </body>
  </worldbody>
</mujoco>
