<mujoco model="hand_arm">
  <!-- Seed 000 second target: a human forearm with a right hand making a pointing gesture. Mocap body, moved
       kinematically by code (d->mocap_pos / d->mocap_quat). Body frame: origin at the wrist, +x = forearm
       direction and pointing direction of the index finger, +z = back of the hand (palm faces -z), +y = thumb
       side. The forearm extends 0.26 m behind the wrist (-x). The index finger has one actuated knuckle joint
       hand_finger about the palm's y axis (0 = straight, positive = flexed towards the palm). -->
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>
  <default>
    <default class="hand">
      <geom contype="0" conaffinity="0" group="0" material="hand_mat_skin" density="1000"/>
    </default>
  </default>
  <asset>
    <material name="hand_mat_skin" rgba="0.88 0.68 0.56 1" specular="0.15" shininess="0.2"/>
    <material name="hand_mat_nail" rgba="0.93 0.78 0.72 1" specular="0.4" shininess="0.5"/>
  </asset>
  <worldbody>
    <!-- default pose: above the kitchen table of baxter_pointing, pointing along -y and 0.2 rad down -->
    <body name="hand_arm" mocap="true" pos="0.85 0.42 0.0" euler="0 0.2 -1.5708" childclass="hand">
      <geom name="hand_forearm" type="capsule" fromto="-0.27 0 0 -0.035 0 0" size="0.035"/>
      <geom name="hand_wrist" type="ellipsoid" pos="-0.012 0 0" size="0.03 0.034 0.022"/>
      <geom name="hand_palm" type="box" pos="0.045 0 0" size="0.045 0.04 0.015"/>
      <!-- curled middle, ring and little fingers (fixed): forward-down from the knuckles, then back under the palm -->
      <geom name="hand_middle_0" type="capsule" fromto="0.088 0.009 -0.002 0.104 0.009 -0.030" size="0.0095"/>
      <geom name="hand_middle_1" type="capsule" fromto="0.104 0.009 -0.030 0.080 0.009 -0.040" size="0.009"/>
      <geom name="hand_ring_0" type="capsule" fromto="0.086 -0.010 -0.002 0.101 -0.010 -0.029" size="0.009"/>
      <geom name="hand_ring_1" type="capsule" fromto="0.101 -0.010 -0.029 0.078 -0.010 -0.038" size="0.0085"/>
      <geom name="hand_little_0" type="capsule" fromto="0.082 -0.028 -0.002 0.094 -0.028 -0.025" size="0.008"/>
      <geom name="hand_little_1" type="capsule" fromto="0.094 -0.028 -0.025 0.075 -0.028 -0.033" size="0.0075"/>
      <!-- thumb tucked against the curled middle finger -->
      <geom name="hand_thumb_0" type="capsule" fromto="0.012 0.036 -0.008 0.048 0.046 -0.022" size="0.0115"/>
      <geom name="hand_thumb_1" type="capsule" fromto="0.048 0.046 -0.022 0.078 0.026 -0.036" size="0.0095"/>
      <!-- extended index finger -->
      <body name="hand_index" pos="0.09 0.027 0.002">
        <joint name="hand_finger" type="hinge" axis="0 1 0" range="-0.2 1.2" damping="0.4" armature="0.001"/>
        <geom name="hand_index_0" type="capsule" fromto="0 0 0 0.043 0 0" size="0.0095"/>
        <geom name="hand_index_1" type="capsule" fromto="0.043 0 0 0.069 0 0" size="0.0088"/>
        <geom name="hand_index_2" type="capsule" fromto="0.069 0 0 0.088 0 0" size="0.008"/>
        <geom name="hand_index_nail" type="box" pos="0.082 0 0.0062" size="0.006 0.0055 0.002" material="hand_mat_nail"/>
        <site name="hand_fingertip" pos="0.096 0 0" size="0.004" group="4"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="hand_finger" joint="hand_finger" kp="20" ctrllimited="true" ctrlrange="-0.2 1.2"/>
  </actuator>
</mujoco>
