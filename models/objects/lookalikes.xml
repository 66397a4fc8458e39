<mujoco model="lookalikes">
  <!-- Objects of the green box's colour and about its size that are not the box: what seed 001's fusion must
       reject (the shape and texture sensors), not only the colour threshold. Each is a static body kept far
       outside the workspace until a scenario moves it in (body_pos + mj_forward):
         lookalike_tin          a plain green tin, 9 cm across and 7 cm tall: round, no print;
         lookalike_printed_box  a box of the green box's size (12 x 8 x 5 cm) in a yellower green, printed
                                otherwise (models/textures/lookalike_printed_face.png: stripes and other words);
         lookalike_bottle_pack  six green bottles (4 cm across, 10 cm tall, white caps) packed 2 x 3 on a
                                12 x 8 cm footprint.
       And green things that are not boxes nor of its size (a scenario's world.green_things):
         lookalike_ball         a green ball 8 cm across, glossy;
         lookalike_mat          a flat green cloth mat, 24 x 18 cm, 3 mm thick: the box's colour, a rectangle, no height;
         lookalike_mug          a green mug, 8 cm across and 9 cm tall, with a handle. -->
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>
  <asset>
    <material name="lookalike_tin_mat" rgba="0.09 0.55 0.14 1" specular="0.3" shininess="0.3"/>
    <texture name="lookalike_printed_tex" type="cube" file="../textures/lookalike_printed_face.png"/>
    <material name="lookalike_printed_mat" texture="lookalike_printed_tex" specular="0.2" shininess="0.2"/>
    <material name="lookalike_bottle_mat" rgba="0.08 0.52 0.16 1" specular="0.5" shininess="0.6"/>
    <material name="lookalike_cap_mat" rgba="0.93 0.93 0.90 1" specular="0.2"/>
    <material name="lookalike_ball_mat" rgba="0.14 0.60 0.16 1" specular="0.6" shininess="0.7"/>
    <material name="lookalike_mat_mat" rgba="0.11 0.58 0.19 1" specular="0.02" shininess="0.02"/>
    <material name="lookalike_mug_mat" rgba="0.10 0.50 0.13 1" specular="0.4" shininess="0.5"/>
  </asset>
  <default>
    <default class="lookalike_bottle">
      <geom type="cylinder" size="0.019 0.05" material="lookalike_bottle_mat" contype="1" conaffinity="1"/>
    </default>
    <default class="lookalike_cap">
      <geom type="cylinder" size="0.011 0.004" material="lookalike_cap_mat" contype="0" conaffinity="0"/>
    </default>
  </default>
  <worldbody>
    <body name="lookalike_tin" pos="6 6 0">
      <geom name="lookalike_tin_geom" type="cylinder" pos="0 0 0.035" size="0.045 0.035" material="lookalike_tin_mat"
            contype="1" conaffinity="1"/>
    </body>
    <body name="lookalike_printed_box" pos="6 6.5 0">
      <geom name="lookalike_printed_box_geom" type="box" pos="0 0 0.025" size="0.06 0.04 0.025"
            material="lookalike_printed_mat" contype="1" conaffinity="1"/>
    </body>
    <body name="lookalike_bottle_pack" pos="6 7 0">
      <geom name="lookalike_bottle_0" class="lookalike_bottle" pos="-0.04 -0.02 0.05"/>
      <geom name="lookalike_bottle_1" class="lookalike_bottle" pos="0 -0.02 0.05"/>
      <geom name="lookalike_bottle_2" class="lookalike_bottle" pos="0.04 -0.02 0.05"/>
      <geom name="lookalike_bottle_3" class="lookalike_bottle" pos="-0.04 0.02 0.05"/>
      <geom name="lookalike_bottle_4" class="lookalike_bottle" pos="0 0.02 0.05"/>
      <geom name="lookalike_bottle_5" class="lookalike_bottle" pos="0.04 0.02 0.05"/>
      <geom name="lookalike_cap_0" class="lookalike_cap" pos="-0.04 -0.02 0.104"/>
      <geom name="lookalike_cap_1" class="lookalike_cap" pos="0 -0.02 0.104"/>
      <geom name="lookalike_cap_2" class="lookalike_cap" pos="0.04 -0.02 0.104"/>
      <geom name="lookalike_cap_3" class="lookalike_cap" pos="-0.04 0.02 0.104"/>
      <geom name="lookalike_cap_4" class="lookalike_cap" pos="0 0.02 0.104"/>
      <geom name="lookalike_cap_5" class="lookalike_cap" pos="0.04 0.02 0.104"/>
    </body>
    <body name="lookalike_ball" pos="6 7.5 0">
      <geom name="lookalike_ball_geom" type="sphere" pos="0 0 0.04" size="0.04" material="lookalike_ball_mat" contype="1" conaffinity="1"/>
    </body>
    <body name="lookalike_mat" pos="6 8 0">
      <geom name="lookalike_mat_geom" type="box" pos="0 0 0.0015" size="0.12 0.09 0.0015" material="lookalike_mat_mat" contype="1"
            conaffinity="1"/>
    </body>
    <body name="lookalike_mug" pos="6 8.5 0">
      <geom name="lookalike_mug_geom" type="cylinder" pos="0 0 0.045" size="0.04 0.045" material="lookalike_mug_mat" contype="1"
            conaffinity="1"/>
      <geom name="lookalike_mug_handle" type="box" pos="0.05 0 0.05" size="0.012 0.006 0.025" material="lookalike_mug_mat" contype="0"
            conaffinity="0"/>
    </body>
  </worldbody>
</mujoco>
