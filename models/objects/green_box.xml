<mujoco model="green_box">
  <!-- Seed 001 target: a green box of known dimensions, 0.12 x 0.08 x 0.05 m (full sizes), free to be placed
       anywhere on the floor. Its texture is a two-tone green checker per face with sparse light-yellow speckles,
       which gives ORB/AKAZE keypoints while the box still thresholds as green in HSV. -->
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>
  <asset>
    <texture name="green_box_tex" type="cube" builtin="checker" mark="random" random="0.015"
             rgb1="0.10 0.62 0.16" rgb2="0.05 0.42 0.09" markrgb="0.85 0.95 0.35" width="128" height="128"/>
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
