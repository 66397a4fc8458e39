<mujoco model="drawer_cabinet">
  <!-- Seed 000 target: a static chest of three drawers with horizontal bar handles. Front faces -x (towards
       the robot at the origin). Body origin = centre of the cabinet's footprint on the floor, at (1.1, 0, -0.93)
       in the Baxter base frame, so the drawer fronts are at x = 0.89 and the back at x = 1.30.
       Carcass 0.40 (x, depth) x 0.50 (y, width) x 0.57 m; top board 0.41 x 0.51 x 0.03 m, so the cabinet spans
       z = -0.93 .. -0.33 and the top surface (drawer_top) is 0.51 x 0.41 m (seed 000 accepts a top of length
       0.3-0.7 and width 0.25-0.6). Drawer fronts are 18 mm proud with 8 mm gaps; each handle is a 0.20 m bar,
       16 mm diameter, standing 35 mm off its front on two posts (bar front face at x = 0.841). -->
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>
  <default>
    <default class="drawer">
      <geom type="box" contype="1" conaffinity="1" group="0"/>
      <default class="drawer_metal">
        <geom type="cylinder" material="drawer_mat_handle" contype="0" conaffinity="0"/>
      </default>
    </default>
  </default>
  <asset>
    <material name="drawer_mat_carcass" rgba="0.90 0.89 0.86 1" specular="0.1" shininess="0.1"/>
    <material name="drawer_mat_plinth" rgba="0.30 0.28 0.26 1" specular="0.1"/>
    <material name="drawer_mat_front" rgba="0.78 0.62 0.43 1" specular="0.15" shininess="0.2"/>
    <material name="drawer_mat_top" rgba="0.66 0.50 0.33 1" specular="0.2" shininess="0.3"/>
    <material name="drawer_mat_handle" rgba="0.62 0.64 0.67 1" specular="0.8" shininess="0.8"/>
  </asset>
  <worldbody>
    <body name="drawer_cabinet" pos="1.1 0 -0.93" childclass="drawer">
      <geom name="drawer_carcass" pos="0.005 0 0.31" size="0.195 0.25 0.26" material="drawer_mat_carcass"/>
      <geom name="drawer_plinth" pos="0.01 0 0.025" size="0.185 0.235 0.025" material="drawer_mat_plinth"/>
      <geom name="drawer_top" pos="-0.005 0 0.585" size="0.205 0.255 0.015" material="drawer_mat_top"/>
      <!-- fronts: bottom (0), middle (1), top (2); carcass front face at x = -0.19 -->
      <geom name="drawer_front_0" pos="-0.199 0 0.1377" size="0.009 0.242 0.0797" material="drawer_mat_front"/>
      <geom name="drawer_front_1" pos="-0.199 0 0.3050" size="0.009 0.242 0.0797" material="drawer_mat_front"/>
      <geom name="drawer_front_2" pos="-0.199 0 0.4723" size="0.009 0.242 0.0797" material="drawer_mat_front"/>
      <!-- handles: bar axis along y at x = -0.208 - 0.035 - 0.008 -->
      <geom name="drawer_handle_0" class="drawer_metal" fromto="-0.251 -0.10 0.1527 -0.251 0.10 0.1527" size="0.008"/>
      <geom name="drawer_handle_post_0a" class="drawer_metal" fromto="-0.208 -0.085 0.1527 -0.247 -0.085 0.1527" size="0.005"/>
      <geom name="drawer_handle_post_0b" class="drawer_metal" fromto="-0.208 0.085 0.1527 -0.247 0.085 0.1527" size="0.005"/>
      <geom name="drawer_handle_1" class="drawer_metal" fromto="-0.251 -0.10 0.3200 -0.251 0.10 0.3200" size="0.008"/>
      <geom name="drawer_handle_post_1a" class="drawer_metal" fromto="-0.208 -0.085 0.3200 -0.247 -0.085 0.3200" size="0.005"/>
      <geom name="drawer_handle_post_1b" class="drawer_metal" fromto="-0.208 0.085 0.3200 -0.247 0.085 0.3200" size="0.005"/>
      <geom name="drawer_handle_2" class="drawer_metal" fromto="-0.251 -0.10 0.4873 -0.251 0.10 0.4873" size="0.008"/>
      <geom name="drawer_handle_post_2a" class="drawer_metal" fromto="-0.208 -0.085 0.4873 -0.247 -0.085 0.4873" size="0.005"/>
      <geom name="drawer_handle_post_2b" class="drawer_metal" fromto="-0.208 0.085 0.4873 -0.247 0.085 0.4873" size="0.005"/>
      <site name="drawer_top_center" pos="-0.005 0 0.60" size="0.01" group="4"/>
      <site name="drawer_front_center" pos="-0.208 0 0.305" size="0.01" group="4"/>
    </body>
  </worldbody>
</mujoco>
