<mujoco model="green_box">
  <!-- Seed 001 target: a green box of known dimensions, 0.12 x 0.08 x 0.05 m (full sizes), placed anywhere on
       the floor. Like the clutter and the look-alikes it is a static body, moved by writing body_pos and
       body_quat: nothing in the scene can touch it (the arm's geoms collide with nothing), so a free joint
       would only add contacts to every physics step (8 of the 11 us a step cost with one). It is printed like a product carton (models/textures/green_box_face.png, every
       face): a wordmark, a ring logo, small type and bars in dark green on green, which give the shape
       sensor keypoints and the texture sensor a pattern while the box still thresholds as green in HSV.
       The path is relative to models/scenes/, the folder of the scenes that include this file. -->
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>
  <asset>
    <texture name="green_box_tex" type="cube" file="../textures/green_box_face.png"/>
    <material name="green_box_mat" texture="green_box_tex" specular="0.2" shininess="0.2"/>
  </asset>
  <worldbody>
    <!-- origin = box centre; resting on a z = 0 floor by default -->
    <body name="green_box" pos="0.25 0.15 0.025">
      <geom name="green_box_geom" type="box" size="0.06 0.04 0.025" material="green_box_mat" mass="0.15" friction="1 0.005 0.0001"/>
    </body>
  </worldbody>
</mujoco>
