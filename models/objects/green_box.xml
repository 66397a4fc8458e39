<mujoco model="green_box">
  <!-- Seed 001 target: a green box of known dimensions, 0.12 x 0.08 x 0.05 m (full sizes), free to be placed
       anywhere on the floor. It is printed like a product carton (models/textures/green_box_face.png, every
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
      <freejoint name="green_box_free"/>
      <geom name="green_box_geom" type="box" size="0.06 0.04 0.025" material="green_box_mat" mass="0.15" friction="1 0.005 0.0001"/>
    </body>
  </worldbody>
</mujoco>
