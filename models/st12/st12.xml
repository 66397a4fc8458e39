<mujoco model="st12">
  <!-- ST Robotics R12 ("ST12") 5-axis vertical articulated arm built from primitives.
       No public axis dimensions exist; the dimensions below were chosen so that the hand camera,
       pointing straight down, can view all of the 1.14 m square workspace centred on the base
       (see models/README.md):
         waist axis = base z axis; shoulder pitch axis at z = 0.35 m
         upper arm (shoulder -> elbow) 0.45 m, forearm (elbow -> wrist pitch) 0.45 m
         wrist pitch axis -> camera optical centre 0.10 m along the tool axis (hand +z)
       Zero pose: arm straight up, tool axis = +z. Pitch joints rotate about the arm-plane normal
       (local +y): a positive angle tips the distal part towards +x (forward). -->
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>

  <default>
    <default class="st12_vis">
      <geom contype="0" conaffinity="0" group="0"/>
    </default>
    <default class="st12_joint">
      <joint type="hinge" limited="true"/>
      <default class="st12_waist"><joint axis="0 0 1" damping="90" armature="0.1"/></default>
      <default class="st12_shoulder"><joint axis="0 1 0" damping="160" armature="0.1"/></default>
      <default class="st12_elbow"><joint axis="0 1 0" damping="75" armature="0.05"/></default>
      <default class="st12_wrist_pitch"><joint axis="0 1 0" damping="10" armature="0.02"/></default>
      <default class="st12_wrist_roll"><joint axis="0 0 1" damping="3" armature="0.01"/></default>
    </default>
    <default class="st12_act">
      <position ctrllimited="true"/>
    </default>
  </default>

  <asset>
    <material name="st12_mat_white" rgba="0.92 0.93 0.95 1" specular="0.4" shininess="0.5"/>
    <material name="st12_mat_blue" rgba="0.45 0.55 0.70 1" specular="0.4" shininess="0.5"/>
    <material name="st12_mat_dark" rgba="0.15 0.16 0.18 1" specular="0.3"/>
    <material name="st12_mat_metal" rgba="0.65 0.66 0.68 1" specular="0.7" shininess="0.7"/>
    <material name="st12_mat_lens" rgba="0.03 0.03 0.08 1" specular="1" shininess="1"/>
  </asset>

  <worldbody>
    <body name="st12" pos="0 0 0" childclass="st12_joint">
      <!-- fixed base on the floor (z = 0) -->
      <geom name="st12_base_plate" class="st12_vis" type="box" pos="0 0 0.01" size="0.13 0.13 0.01" material="st12_mat_dark" mass="5"/>
      <geom name="st12_base" class="st12_vis" type="cylinder" fromto="0 0 0.02 0 0 0.16" size="0.09" material="st12_mat_blue" mass="6"/>
      <body name="st12_waist_link" pos="0 0 0.16">
        <joint name="st12_waist" class="st12_waist" range="-3.0 3.0"/>
        <geom class="st12_vis" type="cylinder" fromto="0 0 0 0 0 0.14" size="0.075" material="st12_mat_white" mass="2"/>
        <geom class="st12_vis" type="box" pos="0 0 0.17" size="0.06 0.075 0.05" material="st12_mat_white" mass="1"/>
        <geom class="st12_vis" type="cylinder" fromto="0 -0.085 0.19 0 0.085 0.19" size="0.05" material="st12_mat_blue" mass="0.5"/>
        <body name="st12_upper_arm" pos="0 0 0.19">
          <joint name="st12_shoulder" class="st12_shoulder" range="-2.6 2.6"/>
          <geom class="st12_vis" type="box" pos="0 0 0.225" size="0.03 0.045 0.19" material="st12_mat_white" mass="1.2"/>
          <geom class="st12_vis" type="cylinder" fromto="0 -0.06 0.45 0 0.06 0.45" size="0.04" material="st12_mat_blue" mass="0.3"/>
          <body name="st12_forearm" pos="0 0 0.45">
            <joint name="st12_elbow" class="st12_elbow" range="-2.7 2.7"/>
            <geom class="st12_vis" type="box" pos="0 0 0.22" size="0.024 0.032 0.19" material="st12_mat_white" mass="0.8"/>
            <geom class="st12_vis" type="cylinder" fromto="0 -0.045 0.45 0 0.045 0.45" size="0.03" material="st12_mat_blue" mass="0.15"/>
            <body name="st12_wrist" pos="0 0 0.45">
              <joint name="st12_wrist_pitch" class="st12_wrist_pitch" range="-2.4 2.4"/>
              <geom class="st12_vis" type="cylinder" fromto="0 0 0.02 0 0 0.045" size="0.028" material="st12_mat_white" mass="0.1"/>
              <body name="st12_hand" pos="0 0 0.045">
                <joint name="st12_wrist_roll" class="st12_wrist_roll" range="-3.0 3.0"/>
                <geom class="st12_vis" type="cylinder" fromto="0 0 0 0 0 0.035" size="0.026" material="st12_mat_metal" mass="0.1"/>
                <!-- Sentech ST-MC33-like board camera in a small housing on the tool axis -->
                <geom name="st12_camera_housing" class="st12_vis" type="box" pos="0 0 0.041" size="0.022 0.022 0.011" material="st12_mat_dark" mass="0.08"/>
                <geom name="st12_camera_lens" class="st12_vis" type="cylinder" pos="0 0 0.0535" size="0.009 0.0015" material="st12_mat_lens" mass="0.005"/>
                <!-- optical centre 0.10 m from the wrist pitch axis along the tool axis; looks along hand +z -->
                <camera name="st12_hand_camera" pos="0 0 0.055" quat="0 1 0 0" fovy="45"/>
                <site name="st12_hand_camera" pos="0 0 0.055" quat="0 1 0 0" size="0.005" rgba="0 1 1 1" group="4"/>
                <site name="st12_tool" pos="0 0 0.06" size="0.004" rgba="1 0 1 1" group="4"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <position name="st12_waist" joint="st12_waist" class="st12_act" kp="2000" ctrlrange="-3.0 3.0"/>
    <position name="st12_shoulder" joint="st12_shoulder" class="st12_act" kp="8000" ctrlrange="-2.6 2.6"/>
    <position name="st12_elbow" joint="st12_elbow" class="st12_act" kp="4000" ctrlrange="-2.7 2.7"/>
    <position name="st12_wrist_pitch" joint="st12_wrist_pitch" class="st12_act" kp="800" ctrlrange="-2.4 2.4"/>
    <position name="st12_wrist_roll" joint="st12_wrist_roll" class="st12_act" kp="200" ctrlrange="-3.0 3.0"/>
  </actuator>
</mujoco>
