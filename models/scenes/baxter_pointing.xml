<mujoco model="baxter_pointing">
  <!-- Seed 000 scenario 2: Baxter with an Xtion-like RGB-D camera on its left wrist looks at a
       kitchen table where a human forearm and hand point across the table (hand_arm is a mocap body).
       World frame = Baxter base frame (x forward, y left, z up); floor at z = -0.93. -->
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>
  <option timestep="0.002" integrator="implicit"/>
  <visual>
    <global offwidth="1280" offheight="960"/>
    <map znear="0.01" zfar="50"/>
    <quality shadowsize="2048" offsamples="0"/>
    <headlight ambient="0.25 0.25 0.25" diffuse="0.25 0.25 0.25" specular="0.05 0.05 0.05"/>
  </visual>
  <statistic extent="2" center="0 0 0"/>

  <asset>
    <texture name="scene_tex_floor" type="2d" builtin="checker" mark="edge" rgb1="0.52 0.52 0.50" rgb2="0.45 0.45 0.44"
             markrgb="0.62 0.62 0.60" width="256" height="256"/>
    <material name="scene_mat_floor" texture="scene_tex_floor" texrepeat="8 8" texuniform="true" specular="0.05" shininess="0.05"/>
  </asset>

  <include file="../baxter/baxter.xml"/>
  <include file="../objects/kitchen.xml"/>
  <include file="../objects/hand_arm.xml"/>

  <worldbody>
    <geom name="floor" type="plane" pos="0 0 -0.93" size="6 6 0.1" material="scene_mat_floor" contype="1" conaffinity="1"/>
    <light name="sun" directional="true" castshadow="true" pos="0 0 4" dir="0.45 -0.25 -1" diffuse="0.6 0.6 0.6" specular="0.2 0.2 0.2"/>
    <light name="fill" directional="false" castshadow="false" pos="-0.6 -1.2 2.2" dir="0.55 0.45 -0.7" cutoff="60" exponent="2"
           diffuse="0.35 0.35 0.35" specular="0.1 0.1 0.1"/>
    <camera name="overview" pos="0.1 1.9 1.2" xyaxes="-0.9255 -0.3786 0.0000 0.2021 -0.4939 0.8457" fovy="50"/>
  </worldbody>

  <!-- home: qpos lists every joint of the scene in model order (see models/README.md); ctrl = actuated joints -->
  <keyframe>
    <key name="home" qpos="0.0248 -2.1168 0.1904 1.5248 -0.4705 1.7542 0.8439 1.0 -2.07 -3.0 2.55 0 0.01 0 0.25 0" ctrl="0.0248 -2.1168 0.1904 1.5248 -0.4705 1.7542 0.8439 1.0 -2.07 -3.0 2.55 0 0.01 0 0.25 0"/>
  </keyframe>
</mujoco>
