<mujoco model="st12_green_box">
  <!-- Seed 001: an ST12 (ST Robotics R12) 5-axis arm with a camera in its hand searches the floor for a green
       box inside the 1.14 m square workspace centred on its base (x, y in [-0.57, 0.57]). Floor at z = 0. -->
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>
  <option timestep="0.002" integrator="Euler"/>
  <visual>
    <global offwidth="1280" offheight="960"/>
    <map znear="0.01" zfar="50"/>
    <quality shadowsize="2048" offsamples="0"/>
    <headlight ambient="0.25 0.25 0.25" diffuse="0.25 0.25 0.25" specular="0.05 0.05 0.05"/>
  </visual>
  <statistic extent="2" center="0 0 0"/>

  <asset>
    <texture name="scene_tex_floor" type="2d" builtin="flat" mark="random" random="0.04" rgb1="0.74 0.70 0.62"
             markrgb="0.66 0.62 0.55" width="512" height="512"/>
    <material name="scene_mat_floor" texture="scene_tex_floor" texrepeat="4 4" texuniform="true" specular="0.05" shininess="0.05"/>
    <material name="scene_mat_marker" rgba="0.25 0.25 0.28 1" specular="0"/>
    <!-- the floors a scenario's world.floors may lay instead (models/textures/make_textures.cc draws them; 1 mm a pixel) -->
    <texture name="scene_tex_floor_wood" type="2d" file="../textures/floor_wood.png"/>
    <material name="scene_mat_floor_wood" texture="scene_tex_floor_wood" texrepeat="3.9 3.9" texuniform="true" specular="0.25" shininess="0.3"/>
    <texture name="scene_tex_floor_carpet" type="2d" file="../textures/floor_carpet.png"/>
    <material name="scene_mat_floor_carpet" texture="scene_tex_floor_carpet" texrepeat="3.9 3.9" texuniform="true" specular="0" shininess="0"/>
    <texture name="scene_tex_floor_lino" type="2d" file="../textures/floor_lino.png"/>
    <material name="scene_mat_floor_lino" texture="scene_tex_floor_lino" texrepeat="3.9 3.9" texuniform="true" specular="0.4" shininess="0.5"/>
    <texture name="scene_tex_floor_pattern" type="2d" file="../textures/floor_pattern.png"/>
    <material name="scene_mat_floor_pattern" texture="scene_tex_floor_pattern" texrepeat="3.9 3.9" texuniform="true" specular="0.3" shininess="0.4"/>
  </asset>

  <include file="../st12/st12.xml"/>
  <include file="../objects/green_box.xml"/>
  <include file="../objects/clutter.xml"/>
  <include file="../objects/lookalikes.xml"/>
  <include file="../objects/occluder.xml"/>

  <worldbody>
    <geom name="floor" type="plane" pos="0 0 0" size="4 4 0.1" material="scene_mat_floor" contype="1" conaffinity="1"/>
    <!-- workspace corner marks (visual only): L-shaped 2 mm tape strips at the corners of the 1.14 m square -->
    <geom name="ws_mark_0x" type="box" pos="0.54 0.56 0.0005" size="0.03 0.01 0.0005" material="scene_mat_marker" contype="0" conaffinity="0"/>
    <geom name="ws_mark_0y" type="box" pos="0.56 0.54 0.0005" size="0.01 0.03 0.0005" material="scene_mat_marker" contype="0" conaffinity="0"/>
    <geom name="ws_mark_1x" type="box" pos="-0.54 0.56 0.0005" size="0.03 0.01 0.0005" material="scene_mat_marker" contype="0" conaffinity="0"/>
    <geom name="ws_mark_1y" type="box" pos="-0.56 0.54 0.0005" size="0.01 0.03 0.0005" material="scene_mat_marker" contype="0" conaffinity="0"/>
    <geom name="ws_mark_2x" type="box" pos="-0.54 -0.56 0.0005" size="0.03 0.01 0.0005" material="scene_mat_marker" contype="0" conaffinity="0"/>
    <geom name="ws_mark_2y" type="box" pos="-0.56 -0.54 0.0005" size="0.01 0.03 0.0005" material="scene_mat_marker" contype="0" conaffinity="0"/>
    <geom name="ws_mark_3x" type="box" pos="0.54 -0.56 0.0005" size="0.03 0.01 0.0005" material="scene_mat_marker" contype="0" conaffinity="0"/>
    <geom name="ws_mark_3y" type="box" pos="0.56 -0.54 0.0005" size="0.01 0.03 0.0005" material="scene_mat_marker" contype="0" conaffinity="0"/>
    <light name="sun" directional="true" castshadow="true" pos="0 0 4" dir="0.3 -0.25 -1" diffuse="0.6 0.6 0.6" specular="0.2 0.2 0.2"/>
    <light name="fill" directional="false" castshadow="false" pos="1.6 -1.4 2.4" dir="-0.5 0.45 -0.75" cutoff="60" exponent="2"
           diffuse="0.3 0.3 0.3" specular="0.1 0.1 0.1"/>
    <!-- two lamps a scenario's world section may switch on (world.lamps), off as modelled -->
    <light name="lamp_a" active="false" directional="false" castshadow="false" pos="-1.2 1.0 2.0" dir="0.45 -0.38 -0.8" cutoff="50"
           exponent="3" diffuse="0.3 0.3 0.3" specular="0.1 0.1 0.1"/>
    <light name="lamp_b" active="false" directional="false" castshadow="false" pos="1.1 1.3 1.8" dir="-0.42 -0.5 -0.75" cutoff="50"
           exponent="3" diffuse="0.3 0.3 0.3" specular="0.1 0.1 0.1"/>
    <camera name="overview" pos="1.3 -1.1 1.2" xyaxes="0.6606 0.7507 -0.0000 -0.3808 0.3351 0.8618" fovy="45"/>
    <!-- straight down over the workspace (image right = +x, image up = +y): seeksim report draws search paths on it -->
    <camera name="top" pos="0 0 2.4" xyaxes="1 0 0 0 1 0" fovy="32"/>
  </worldbody>

  <!-- home: qpos lists every joint of the scene in model order (see models/README.md); ctrl = actuated joints -->
  <keyframe>
    <key name="home" qpos="0 -0.3015 1.6017 1.8414 -1.5708" ctrl="0 -0.3015 1.6017 1.8414 -1.5708"/>
  </keyframe>
</mujoco>
