<mujoco model="baxter">
  <!-- Rethink Baxter built from primitives. Kinematics (joint origins, axes, ranges) follow the public
       baxter_description URDF as tabulated in shared/reference/baxter.md. Body "baxter" = URDF torso/base
       frame = world origin; the floor is 0.93 m below (put the floor plane in the scene, at z=-0.93). -->
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>

  <default>
    <default class="baxter_vis">
      <geom contype="0" conaffinity="0" group="0"/>
    </default>
    <default class="baxter_joint">
      <joint type="hinge" axis="0 0 1" limited="true" damping="10" armature="0.05"/>
      <default class="baxter_s0"><joint damping="110" armature="0.1"/></default>
      <default class="baxter_s1"><joint damping="220" armature="0.1"/></default>
      <default class="baxter_e0"><joint damping="90" armature="0.08"/></default>
      <default class="baxter_e1"><joint damping="130" armature="0.08"/></default>
      <default class="baxter_w0"><joint damping="30" armature="0.05"/></default>
      <default class="baxter_w1"><joint damping="35" armature="0.05"/></default>
      <default class="baxter_w2"><joint damping="12" armature="0.03"/></default>
    </default>
    <default class="baxter_act">
      <position ctrllimited="true"/>
    </default>
  </default>

  <asset>
    <material name="baxter_mat_red" rgba="0.72 0.06 0.06 1" specular="0.4" shininess="0.4"/>
    <material name="baxter_mat_dark" rgba="0.12 0.12 0.13 1" specular="0.3" shininess="0.3"/>
    <material name="baxter_mat_black" rgba="0.04 0.04 0.04 1" specular="0.2" shininess="0.2"/>
    <material name="baxter_mat_grey" rgba="0.55 0.56 0.58 1" specular="0.5" shininess="0.5"/>
    <material name="baxter_mat_lens" rgba="0.05 0.05 0.2 1" specular="1" shininess="1"/>
    <material name="baxter_mat_screen" rgba="0.85 0.55 0.15 1" emission="0.3" specular="0.6" shininess="0.8"/>
    <material name="baxter_mat_pedestal" rgba="0.25 0.25 0.27 1" specular="0.2"/>
  </asset>

  <worldbody>
    <body name="baxter" pos="0 0 0" childclass="baxter_joint">
      <!-- pedestal: floor (z=-0.93) to base plate -->
      <geom name="baxter_pedestal_foot" class="baxter_vis" type="cylinder" fromto="0 0 -0.93 0 0 -0.88" size="0.34" material="baxter_mat_pedestal" mass="20"/>
      <geom name="baxter_pedestal_column" class="baxter_vis" type="cylinder" fromto="0 0 -0.88 0 0 -0.06" size="0.09" material="baxter_mat_pedestal" mass="10"/>
      <geom name="baxter_base_plate" class="baxter_vis" type="box" pos="-0.02 0 -0.03" size="0.16 0.16 0.03" material="baxter_mat_dark" mass="5"/>
      <!-- torso -->
      <geom name="baxter_torso_lower" class="baxter_vis" type="box" pos="-0.03 0 0.11" size="0.13 0.14 0.11" material="baxter_mat_black" mass="10"/>
      <geom name="baxter_torso_upper" class="baxter_vis" type="box" pos="-0.04 0 0.32" size="0.14 0.16 0.10" material="baxter_mat_dark" mass="8"/>
      <geom name="baxter_shoulder_block_l" class="baxter_vis" type="box" pos="0.0 0.175 0.08" size="0.07 0.05 0.05" quat="0.9238795 0 0 0.3826834" material="baxter_mat_black" mass="1"/>
      <geom name="baxter_shoulder_block_r" class="baxter_vis" type="box" pos="0.0 -0.175 0.08" size="0.07 0.05 0.05" quat="0.9238795 0 0 -0.3826834" material="baxter_mat_black" mass="1"/>
      <geom name="baxter_chest" class="baxter_vis" type="box" pos="-0.05 0 0.46" size="0.11 0.12 0.04" material="baxter_mat_red" mass="2"/>
      <geom name="baxter_sonar_ring" class="baxter_vis" type="cylinder" fromto="0.02 0 0.50 0.02 0 0.56" size="0.075" material="baxter_mat_black" mass="0.5"/>
      <geom name="baxter_neck" class="baxter_vis" type="cylinder" fromto="0.06 0 0.56 0.06 0 0.66" size="0.035" material="baxter_mat_grey" mass="0.5"/>
      <!-- head (fixed, head_pan = 0): display tilted down, as Baxter's screen -->
      <geom name="baxter_head" class="baxter_vis" type="box" pos="0.09 0 0.70" size="0.04 0.15 0.10" euler="0 0.35 0" material="baxter_mat_black" mass="1"/>
      <geom name="baxter_screen" class="baxter_vis" type="box" pos="0.132 0 0.685" size="0.003 0.125 0.078" euler="0 0.35 0" material="baxter_mat_screen" mass="0.05"/>
      <geom name="baxter_head_cam_housing" class="baxter_vis" type="box" pos="0.15 0 0.82" size="0.025 0.03 0.015" material="baxter_mat_dark" mass="0.05"/>
      <!-- head camera: looks forward and 0.75 rad (43 deg) down; image right = -y -->
      <camera name="head_camera" pos="0.18 0 0.82" xyaxes="0 -1 0 0.6816388 0 0.7316889" fovy="45"/>
      <site name="head_camera" pos="0.18 0 0.82" xyaxes="0 -1 0 0.6816388 0 0.7316889" size="0.006" rgba="0 1 1 1" group="4"/>
      <body name="left_arm_mount" pos="0.024645 0.219645 0.118588" euler="0 0 0.7854">
        <geom class="baxter_vis" type="cylinder" fromto="0.055695 0 -0.05 0.055695 0 0.005" size="0.078" material="baxter_mat_grey" mass="0.5"/>
        <body name="left_upper_shoulder" pos="0.055695 0 0.011038">
          <joint name="left_s0" class="baxter_s0" range="-1.70168 1.70168"/>
          <geom class="baxter_vis" type="cylinder" fromto="0 0 0 0 0 0.2" size="0.072" material="baxter_mat_red" mass="1.2"/>
          <geom class="baxter_vis" type="capsule" fromto="0 0 0.2 0.069 0 0.27035" size="0.06" material="baxter_mat_red" mass="0.3"/>
          <geom class="baxter_vis" type="cylinder" fromto="0.069 -0.075 0.27035 0.069 0.075 0.27035" size="0.07" material="baxter_mat_dark" mass="0.4"/>
          <body name="left_lower_shoulder" pos="0.069 0 0.27035" euler="-1.5708 0 0">
            <joint name="left_s1" class="baxter_s1" range="-2.147 1.047"/>
            <geom class="baxter_vis" type="capsule" fromto="0.02 0 0 0.1 0 0" size="0.066" material="baxter_mat_dark" mass="0.6"/>
            <body name="left_upper_elbow" pos="0.102 0 0" euler="1.5708 0 1.5708">
              <joint name="left_e0" class="baxter_e0" range="-3.05418 3.05418"/>
              <geom class="baxter_vis" type="cylinder" fromto="0 0 0 0 0 0.2" size="0.066" material="baxter_mat_red" mass="0.8"/>
              <geom class="baxter_vis" type="capsule" fromto="0 0 0.2 0.069 0 0.26242" size="0.058" material="baxter_mat_red" mass="0.2"/>
              <geom class="baxter_vis" type="cylinder" fromto="0.069 -0.065 0.26242 0.069 0.065 0.26242" size="0.066" material="baxter_mat_dark" mass="0.3"/>
              <body name="left_lower_elbow" pos="0.069 0 0.26242" euler="-1.5708 -1.5708 0">
                <joint name="left_e1" class="baxter_e1" range="-0.05 2.618"/>
                <geom class="baxter_vis" type="capsule" fromto="0.02 0 0 0.1 0 0" size="0.06" material="baxter_mat_dark" mass="0.4"/>
                <body name="left_upper_forearm" pos="0.10359 0 0" euler="1.5708 0 1.5708">
                  <joint name="left_w0" class="baxter_w0" range="-3.059 3.059"/>
                  <geom class="baxter_vis" type="cylinder" fromto="0 0 0 0 0 0.22" size="0.056" material="baxter_mat_red" mass="0.5"/>
                  <geom class="baxter_vis" type="cylinder" fromto="0.01 -0.055 0.2707 0.01 0.055 0.2707" size="0.05" material="baxter_mat_dark" mass="0.2"/>
                  <body name="left_lower_forearm" pos="0.01 0 0.2707" euler="-1.5708 -1.5708 0">
                    <joint name="left_w1" class="baxter_w1" range="-1.5708 2.094"/>
                    <geom class="baxter_vis" type="capsule" fromto="0.02 0 0 0.1 0 0" size="0.046" material="baxter_mat_grey" mass="0.25"/>
                    <body name="left_wrist" pos="0.115975 0 0" euler="1.5708 0 1.5708">
                      <joint name="left_w2" class="baxter_w2" range="-3.059 3.059"/>
                      <geom class="baxter_vis" type="cylinder" fromto="0 0 0 0 0 0.1" size="0.043" material="baxter_mat_dark" mass="0.2"/>
                      <body name="left_hand" pos="0 0 0.11355">
                        <geom class="baxter_vis" type="cylinder" fromto="0 0 -0.012 0 0 0.025" size="0.047" material="baxter_mat_grey" mass="0.1"/>
                        <!-- ASUS Xtion PRO-like RGB-D sensor on a bracket, offset along the hand's +x so the fingers stay out of view -->
                        <geom name="left_xtion_bracket" class="baxter_vis" type="box" pos="0.05 0 0.005" size="0.02 0.02 0.012" material="baxter_mat_grey" mass="0.03"/>
                        <geom name="left_xtion" class="baxter_vis" type="box" pos="0.078 0 0.012" size="0.018 0.09 0.02" material="baxter_mat_black" mass="0.15"/>
                        <geom name="left_xtion_lens" class="baxter_vis" type="cylinder" pos="0.078 0.025 0.032" size="0.007 0.001" material="baxter_mat_lens" mass="0.001"/>
                        <camera name="left_wrist_camera" pos="0.078 0 0.034" quat="0 0.70710678 -0.70710678 0" fovy="45.1"/>
                        <site name="left_wrist_camera" pos="0.078 0 0.034" quat="0 0.70710678 -0.70710678 0" size="0.006" rgba="0 1 1 1" group="4"/>
                        <body name="left_gripper_base" pos="0 0 0.025">
                          <geom class="baxter_vis" type="box" pos="0 0 0.022" size="0.024 0.055 0.022" material="baxter_mat_black" mass="0.2"/>
                          <geom name="left_finger_0" class="baxter_vis" type="box" pos="0 0.036 0.095" size="0.007 0.009 0.052" material="baxter_mat_grey" mass="0.03"/>
                          <geom name="left_finger_1" class="baxter_vis" type="box" pos="0 -0.036 0.095" size="0.007 0.009 0.052" material="baxter_mat_grey" mass="0.03"/>
                          <site name="left_gripper" pos="0 0 0.147" size="0.005" rgba="1 0 1 1" group="4"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="right_arm_mount" pos="0.024645 -0.219645 0.118588" euler="0 0 -0.7854">
        <geom class="baxter_vis" type="cylinder" fromto="0.055695 0 -0.05 0.055695 0 0.005" size="0.078" material="baxter_mat_grey" mass="0.5"/>
        <body name="right_upper_shoulder" pos="0.055695 0 0.011038">
          <joint name="right_s0" class="baxter_s0" range="-1.70168 1.70168"/>
          <geom class="baxter_vis" type="cylinder" fromto="0 0 0 0 0 0.2" size="0.072" material="baxter_mat_red" mass="1.2"/>
          <geom class="baxter_vis" type="capsule" fromto="0 0 0.2 0.069 0 0.27035" size="0.06" material="baxter_mat_red" mass="0.3"/>
          <geom class="baxter_vis" type="cylinder" fromto="0.069 -0.075 0.27035 0.069 0.075 0.27035" size="0.07" material="baxter_mat_dark" mass="0.4"/>
          <body name="right_lower_shoulder" pos="0.069 0 0.27035" euler="-1.5708 0 0">
            <joint name="right_s1" class="baxter_s1" range="-2.147 1.047"/>
            <geom class="baxter_vis" type="capsule" fromto="0.02 0 0 0.1 0 0" size="0.066" material="baxter_mat_dark" mass="0.6"/>
            <body name="right_upper_elbow" pos="0.102 0 0" euler="1.5708 0 1.5708">
              <joint name="right_e0" class="baxter_e0" range="-3.05418 3.05418"/>
              <geom class="baxter_vis" type="cylinder" fromto="0 0 0 0 0 0.2" size="0.066" material="baxter_mat_red" mass="0.8"/>
              <geom class="baxter_vis" type="capsule" fromto="0 0 0.2 0.069 0 0.26242" size="0.058" material="baxter_mat_red" mass="0.2"/>
              <geom class="baxter_vis" type="cylinder" fromto="0.069 -0.065 0.26242 0.069 0.065 0.26242" size="0.066" material="baxter_mat_dark" mass="0.3"/>
              <body name="right_lower_elbow" pos="0.069 0 0.26242" euler="-1.5708 -1.5708 0">
                <joint name="right_e1" class="baxter_e1" range="-0.05 2.618"/>
                <geom class="baxter_vis" type="capsule" fromto="0.02 0 0 0.1 0 0" size="0.06" material="baxter_mat_dark" mass="0.4"/>
                <body name="right_upper_forearm" pos="0.10359 0 0" euler="1.5708 0 1.5708">
                  <joint name="right_w0" class="baxter_w0" range="-3.059 3.059"/>
                  <geom class="baxter_vis" type="cylinder" fromto="0 0 0 0 0 0.22" size="0.056" material="baxter_mat_red" mass="0.5"/>
                  <geom class="baxter_vis" type="cylinder" fromto="0.01 -0.055 0.2707 0.01 0.055 0.2707" size="0.05" material="baxter_mat_dark" mass="0.2"/>
                  <body name="right_lower_forearm" pos="0.01 0 0.2707" euler="-1.5708 -1.5708 0">
                    <joint name="right_w1" class="baxter_w1" range="-1.5708 2.094"/>
                    <geom class="baxter_vis" type="capsule" fromto="0.02 0 0 0.1 0 0" size="0.046" material="baxter_mat_grey" mass="0.25"/>
                    <body name="right_wrist" pos="0.115975 0 0" euler="1.5708 0 1.5708">
                      <joint name="right_w2" class="baxter_w2" range="-3.059 3.059"/>
                      <geom class="baxter_vis" type="cylinder" fromto="0 0 0 0 0 0.1" size="0.043" material="baxter_mat_dark" mass="0.2"/>
                      <body name="right_hand" pos="0 0 0.11355">
                        <geom class="baxter_vis" type="cylinder" fromto="0 0 -0.012 0 0 0.025" size="0.047" material="baxter_mat_grey" mass="0.1"/>
                        <!-- ASUS Xtion PRO-like RGB-D sensor on a bracket, offset along the hand's +x so the fingers stay out of view -->
                        <geom name="right_xtion_bracket" class="baxter_vis" type="box" pos="0.05 0 0.005" size="0.02 0.02 0.012" material="baxter_mat_grey" mass="0.03"/>
                        <geom name="right_xtion" class="baxter_vis" type="box" pos="0.078 0 0.012" size="0.018 0.09 0.02" material="baxter_mat_black" mass="0.15"/>
                        <geom name="right_xtion_lens" class="baxter_vis" type="cylinder" pos="0.078 0.025 0.032" size="0.007 0.001" material="baxter_mat_lens" mass="0.001"/>
                        <camera name="right_wrist_camera" pos="0.078 0 0.034" quat="0 0.70710678 -0.70710678 0" fovy="45.1"/>
                        <site name="right_wrist_camera" pos="0.078 0 0.034" quat="0 0.70710678 -0.70710678 0" size="0.006" rgba="0 1 1 1" group="4"/>
                        <body name="right_gripper_base" pos="0 0 0.025">
                          <geom class="baxter_vis" type="box" pos="0 0 0.022" size="0.024 0.055 0.022" material="baxter_mat_black" mass="0.2"/>
                          <geom name="right_finger_0" class="baxter_vis" type="box" pos="0 0.036 0.095" size="0.007 0.009 0.052" material="baxter_mat_grey" mass="0.03"/>
                          <geom name="right_finger_1" class="baxter_vis" type="box" pos="0 -0.036 0.095" size="0.007 0.009 0.052" material="baxter_mat_grey" mass="0.03"/>
                          <site name="right_gripper" pos="0 0 0.147" size="0.005" rgba="1 0 1 1" group="4"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <position name="left_s0" joint="left_s0" class="baxter_act" kp="3000" ctrlrange="-1.70168 1.70168"/>
    <position name="left_s1" joint="left_s1" class="baxter_act" kp="12000" ctrlrange="-2.147 1.047"/>
    <position name="left_e0" joint="left_e0" class="baxter_act" kp="3000" ctrlrange="-3.05418 3.05418"/>
    <position name="left_e1" joint="left_e1" class="baxter_act" kp="6000" ctrlrange="-0.05 2.618"/>
    <position name="left_w0" joint="left_w0" class="baxter_act" kp="1000" ctrlrange="-3.059 3.059"/>
    <position name="left_w1" joint="left_w1" class="baxter_act" kp="1500" ctrlrange="-1.5708 2.094"/>
    <position name="left_w2" joint="left_w2" class="baxter_act" kp="400" ctrlrange="-3.059 3.059"/>
    <position name="right_s0" joint="right_s0" class="baxter_act" kp="3000" ctrlrange="-1.70168 1.70168"/>
    <position name="right_s1" joint="right_s1" class="baxter_act" kp="12000" ctrlrange="-2.147 1.047"/>
    <position name="right_e0" joint="right_e0" class="baxter_act" kp="3000" ctrlrange="-3.05418 3.05418"/>
    <position name="right_e1" joint="right_e1" class="baxter_act" kp="6000" ctrlrange="-0.05 2.618"/>
    <position name="right_w0" joint="right_w0" class="baxter_act" kp="1000" ctrlrange="-3.059 3.059"/>
    <position name="right_w1" joint="right_w1" class="baxter_act" kp="1500" ctrlrange="-1.5708 2.094"/>
    <position name="right_w2" joint="right_w2" class="baxter_act" kp="400" ctrlrange="-3.059 3.059"/>
  </actuator>
</mujoco>
