<mujoco model="hand_arm">
  <!-- Seed 000 second target: a human forearm in a shirt sleeve with a right hand making a pointing gesture.
       Mocap body hand_arm, moved kinematically by code (d->mocap_pos / d->mocap_quat). Its frame: origin at the
       wrist, +x = forearm direction (the pointing direction, seed 000 VII.B), +z = back of the hand, +y = thumb
       side. The sleeve extends 0.27 m behind the wrist (-x); its top is flat, like cloth over a forearm.
       Child body hand (the palm) bends at the wrist: hinge hand_wrist about y (positive = the hand tilts down,
       towards -z). The index finger bends at its knuckle: hinge hand_finger about y (0 = straight, positive =
       flexed towards the palm). The backs of the palm and the straight index finger are flush (z = 0.015), so
       a depth camera sees them as one surface with the pointing-hand outline. -->
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>
  <default>
    <default class="hand">
      <geom type="box" contype="0" conaffinity="0" group="0" material="hand_mat_skin" density="300"/>
    </default>
  </default>
  <asset>
    <material name="hand_mat_skin" rgba="0.88 0.68 0.56 1" specular="0.15" shininess="0.2"/>
    <material name="hand_mat_nail" rgba="0.93 0.78 0.72 1" specular="0.4" shininess="0.5"/>
    <material name="hand_mat_sleeve" rgba="0.22 0.30 0.48 1" specular="0.05" shininess="0.05"/>
  </asset>
  <worldbody>
    <!-- default pose: above the kitchen table of baxter_pointing, pointing along -y and 0.2 rad down -->
    <body name="hand_arm" mocap="true" pos="0.85 0.42 0.0" euler="0 0.2 -1.5708" childclass="hand">
      <geom name="hand_sleeve" pos="-0.16 0 -0.003" size="0.12 0.036 0.025" material="hand_mat_sleeve"/>
      <geom name="hand_sleeve_under" type="capsule" fromto="-0.28 0 -0.010 -0.04 0 -0.010" size="0.026" material="hand_mat_sleeve"/>
      <geom name="hand_forearm" type="ellipsoid" pos="-0.035 0 -0.002" size="0.03 0.032 0.021"/>
      <body name="hand" pos="0 0 0">
        <joint name="hand_wrist" type="hinge" axis="0 1 0" range="-0.6 0.9" damping="2" armature="0.002"/>
        <geom name="hand_wrist" type="ellipsoid" pos="-0.004 0 -0.001" size="0.026 0.034 0.018"/>
        <geom name="hand_palm" pos="0.05 0 0" size="0.045 0.04 0.015"/>
        <!-- curled middle, ring and little fingers (fixed): forward-down from the knuckles, then back under the palm -->
        <geom name="hand_middle_0" type="capsule" fromto="0.093 0.009 -0.002 0.108 0.009 -0.030" size="0.0095"/>
        <geom name="hand_middle_1" type="capsule" fromto="0.108 0.009 -0.030 0.084 0.009 -0.040" size="0.009"/>
        <geom name="hand_ring_0" type="capsule" fromto="0.091 -0.010 -0.002 0.105 -0.010 -0.029" size="0.009"/>
        <geom name="hand_ring_1" type="capsule" fromto="0.105 -0.010 -0.029 0.082 -0.010 -0.038" size="0.0085"/>
        <geom name="hand_little_0" type="capsule" fromto="0.087 -0.028 -0.002 0.098 -0.028 -0.025" size="0.008"/>
        <geom name="hand_little_1" type="capsule" fromto="0.098 -0.028 -0.025 0.079 -0.028 -0.033" size="0.0075"/>
        <!-- thumb tucked against the curled middle finger -->
        <geom name="hand_thumb_0" type="capsule" fromto="0.017 0.038 -0.008 0.053 0.048 -0.022" size="0.0115"/>
        <geom name="hand_thumb_1" type="capsule" fromto="0.053 0.048 -0.022 0.083 0.026 -0.036" size="0.0095"/>
        <!-- extended index finger: three phalanges with flat backs, 0.09 m from knuckle to tip -->
        <body name="hand_index" pos="0.095 0.027 0.006">
          <joint name="hand_finger" type="hinge" axis="0 1 0" range="-0.2 1.2" damping="0.4" armature="0.001"/>
          <geom name="hand_index_0" pos="0.022 0 0" size="0.022 0.0095 0.009"/>
          <geom name="hand_index_1" pos="0.0565 0 -0.0005" size="0.0125 0.009 0.0085"/>
          <geom name="hand_index_2" pos="0.0785 0 -0.001" size="0.0095 0.0085 0.008"/>
          <geom name="hand_index_tip" type="capsule" fromto="0.088 -0.004 -0.003 0.088 0.004 -0.003" size="0.0055"/>
          <geom name="hand_index_nail" pos="0.080 0 0.0075" size="0.0065 0.0055 0.0006" material="hand_mat_nail"/>
          <site name="hand_fingertip" pos="0.093 0 0" size="0.004" group="4"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="hand_wrist" joint="hand_wrist" kp="40" ctrllimited="true" ctrlrange="-0.6 0.9"/>
    <position name="hand_finger" joint="hand_finger" kp="20" ctrllimited="true" ctrlrange="-0.2 1.2"/>
  </actuator>
</mujoco>
