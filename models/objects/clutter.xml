<mujoco model="clutter">
  <!-- Static non-green distractors for the ST12 floor (z = 0), inside the 1.14 m square workspace.
       Move them by editing m->body_pos (static bodies) and calling mj_forward. -->
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>
  <default>
    <default class="clutter">
      <geom contype="1" conaffinity="1" group="0"/>
    </default>
  </default>
  <asset>
    <texture name="clutter_tex_card" type="cube" builtin="checker" mark="random" random="0.02"
             rgb1="0.72 0.55 0.35" rgb2="0.62 0.46 0.28" markrgb="0.2 0.2 0.2" width="64" height="64"/>
    <material name="clutter_mat_red" rgba="0.80 0.12 0.10 1" specular="0.3"/>
    <material name="clutter_mat_blue" rgba="0.12 0.25 0.75 1" specular="0.3"/>
    <material name="clutter_mat_yellow" rgba="0.92 0.80 0.12 1" specular="0.3"/>
    <material name="clutter_mat_card" texture="clutter_tex_card" specular="0.1"/>
    <material name="clutter_mat_white" rgba="0.90 0.90 0.88 1" specular="0.5"/>
  </asset>
  <worldbody>
    <body name="clutter_0" pos="-0.30 0.35 0" euler="0 0 0.4" childclass="clutter">
      <geom name="clutter_0_geom" type="box" pos="0 0 0.03" size="0.05 0.035 0.03" material="clutter_mat_red"/>
    </body>
    <body name="clutter_1" pos="0.38 -0.28 0" childclass="clutter">
      <geom name="clutter_1_geom" type="cylinder" pos="0 0 0.05" size="0.035 0.05" material="clutter_mat_blue"/>
    </body>
    <body name="clutter_2" pos="-0.35 -0.30 0" euler="0 0 -0.7" childclass="clutter">
      <geom name="clutter_2_geom" type="box" pos="0 0 0.04" size="0.08 0.06 0.04" material="clutter_mat_card"/>
    </body>
    <body name="clutter_3" pos="0.12 0.42 0" euler="0 0 1.1" childclass="clutter">
      <geom name="clutter_3_geom" type="box" pos="0 0 0.015" size="0.06 0.03 0.015" material="clutter_mat_yellow"/>
    </body>
    <body name="clutter_4" pos="0.45 0.40 0" childclass="clutter">
      <geom name="clutter_4_geom" type="sphere" pos="0 0 0.035" size="0.035" material="clutter_mat_white"/>
    </body>
  </worldbody>
</mujoco>
