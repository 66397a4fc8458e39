<mujoco model="kitchen">
  <!-- Kitchen for baxter_pointing (Baxter base frame, floor at z = -0.93). All static.
       table: 0.80 (x) x 1.20 (y) m, top at z = -0.18 (0.75 m above the floor), centred at x = 0.9.
       shelf (with microwave) across the table from the robot, fridge on the -y side; fronts face -x.
       mug, bowl, bottle stand on the table top (body origins at the table surface). -->
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>
  <default>
    <default class="kitchen">
      <geom type="box" contype="1" conaffinity="1" group="0"/>
      <default class="kitchen_deco">
        <geom contype="0" conaffinity="0"/>
      </default>
    </default>
  </default>
  <asset>
    <texture name="kitchen_tex_wood" type="2d" builtin="gradient" rgb1="0.70 0.52 0.34" rgb2="0.58 0.41 0.25" width="256" height="256"/>
    <material name="kitchen_mat_tabletop" texture="kitchen_tex_wood" texrepeat="1 1" specular="0.2" shininess="0.3"/>
    <material name="kitchen_mat_wood" rgba="0.62 0.46 0.30 1" specular="0.1"/>
    <material name="kitchen_mat_shelf" rgba="0.85 0.84 0.80 1" specular="0.1"/>
    <material name="kitchen_mat_mw_body" rgba="0.80 0.80 0.80 1" specular="0.5" shininess="0.5"/>
    <material name="kitchen_mat_mw_panel" rgba="0.25 0.25 0.27 1" specular="0.4"/>
    <material name="kitchen_mat_window" rgba="0.05 0.06 0.07 1" specular="0.9" shininess="0.9"/>
    <material name="kitchen_mat_steel" rgba="0.70 0.72 0.74 1" specular="0.8" shininess="0.8"/>
    <material name="kitchen_mat_fridge" rgba="0.93 0.93 0.92 1" specular="0.4" shininess="0.4"/>
    <material name="kitchen_mat_seam" rgba="0.20 0.20 0.20 1"/>
    <material name="kitchen_mat_mug" rgba="0.85 0.20 0.15 1" specular="0.5" shininess="0.6"/>
    <material name="kitchen_mat_inside" rgba="0.30 0.08 0.06 1"/>
    <material name="kitchen_mat_bowl" rgba="0.90 0.90 0.85 1" specular="0.5" shininess="0.6"/>
    <material name="kitchen_mat_bowl_in" rgba="0.75 0.74 0.68 1"/>
    <material name="kitchen_mat_bottle" rgba="0.15 0.35 0.65 1" specular="0.8" shininess="0.8"/>
    <material name="kitchen_mat_cap" rgba="0.95 0.95 0.95 1"/>
  </asset>
  <worldbody>
    <body name="table" pos="0.9 0 -0.93" childclass="kitchen">
      <geom name="table_top" pos="0 0 0.73" size="0.40 0.60 0.02" material="kitchen_mat_tabletop"/>
      <geom name="table_leg_0" pos="0.36 0.56 0.355" size="0.025 0.025 0.355" material="kitchen_mat_wood"/>
      <geom name="table_leg_1" pos="0.36 -0.56 0.355" size="0.025 0.025 0.355" material="kitchen_mat_wood"/>
      <geom name="table_leg_2" pos="-0.36 0.56 0.355" size="0.025 0.025 0.355" material="kitchen_mat_wood"/>
      <geom name="table_leg_3" pos="-0.36 -0.56 0.355" size="0.025 0.025 0.355" material="kitchen_mat_wood"/>
    </body>

    <!-- open shelf unit across the table from the robot (front faces -x): 0.40 deep, 1.20 wide, 1.20 tall;
         boards at 0.02, 0.40, 0.80, 1.19 m. The microwave stands on board_2 at its -y end. -->
    <body name="shelf" pos="1.62 -0.30 -0.93" childclass="kitchen">
      <geom name="shelf_side_0" pos="0 0.59 0.60" size="0.20 0.01 0.60" material="kitchen_mat_shelf"/>
      <geom name="shelf_side_1" pos="0 -0.59 0.60" size="0.20 0.01 0.60" material="kitchen_mat_shelf"/>
      <geom name="shelf_back" pos="0.19 0 0.60" size="0.01 0.58 0.60" material="kitchen_mat_shelf"/>
      <geom name="shelf_board_0" pos="0 0 0.02" size="0.20 0.58 0.02" material="kitchen_mat_shelf"/>
      <geom name="shelf_board_1" pos="0 0 0.40" size="0.20 0.58 0.01" material="kitchen_mat_shelf"/>
      <geom name="shelf_board_2" pos="0 0 0.80" size="0.20 0.58 0.01" material="kitchen_mat_shelf"/>
      <geom name="shelf_board_3" pos="0 0 1.19" size="0.20 0.58 0.01" material="kitchen_mat_shelf"/>
    </body>

    <!-- microwave on the shelf's board_2 (top surface 0.81 m above the floor, just above the table); door faces -x -->
    <body name="microwave" pos="1.62 -0.58 -0.12" childclass="kitchen">
      <geom name="microwave_body" pos="0 0 0.14" size="0.17 0.25 0.14" mass="15" material="kitchen_mat_mw_body"/>
      <geom name="microwave_door" pos="-0.175 0.055 0.14" size="0.005 0.185 0.125" material="kitchen_mat_mw_body"/>
      <geom name="microwave_window" class="kitchen_deco" pos="-0.1805 0.075 0.14" size="0.0005 0.13 0.085" material="kitchen_mat_window"/>
      <geom name="microwave_panel" class="kitchen_deco" pos="-0.1705 -0.19 0.14" size="0.0005 0.05 0.125" material="kitchen_mat_mw_panel"/>
      <geom name="microwave_handle" class="kitchen_deco" type="cylinder" fromto="-0.205 -0.11 0.05 -0.205 -0.11 0.23" size="0.008" material="kitchen_mat_steel"/>
      <geom name="microwave_handle_post_0" class="kitchen_deco" type="cylinder" fromto="-0.18 -0.11 0.06 -0.20 -0.11 0.06" size="0.005" material="kitchen_mat_steel"/>
      <geom name="microwave_handle_post_1" class="kitchen_deco" type="cylinder" fromto="-0.18 -0.11 0.22 -0.20 -0.11 0.22" size="0.005" material="kitchen_mat_steel"/>
    </body>

    <!-- fridge: 0.70 x 0.70 x 1.80 m, freezer door on top; doors face -x -->
    <body name="fridge" pos="1.05 -1.20 -0.93" childclass="kitchen">
      <geom name="fridge_body" pos="0.01 0 0.90" size="0.34 0.35 0.90" mass="80" material="kitchen_mat_fridge"/>
      <geom name="fridge_seam" class="kitchen_deco" pos="-0.331 0 1.19" size="0.001 0.35 0.006" material="kitchen_mat_seam"/>
      <geom name="fridge_door_0" pos="-0.345 0 0.60" size="0.015 0.345 0.585" material="kitchen_mat_fridge"/>
      <geom name="fridge_door_1" pos="-0.345 0 1.49" size="0.015 0.345 0.295" material="kitchen_mat_fridge"/>
      <geom name="fridge_handle_0" class="kitchen_deco" type="cylinder" fromto="-0.40 0.28 0.80 -0.40 0.28 1.12" size="0.012" material="kitchen_mat_steel"/>
      <geom name="fridge_handle_0_post_0" class="kitchen_deco" type="cylinder" fromto="-0.36 0.28 0.82 -0.40 0.28 0.82" size="0.008" material="kitchen_mat_steel"/>
      <geom name="fridge_handle_0_post_1" class="kitchen_deco" type="cylinder" fromto="-0.36 0.28 1.10 -0.40 0.28 1.10" size="0.008" material="kitchen_mat_steel"/>
      <geom name="fridge_handle_1" class="kitchen_deco" type="cylinder" fromto="-0.40 0.28 1.26 -0.40 0.28 1.50" size="0.012" material="kitchen_mat_steel"/>
      <geom name="fridge_handle_1_post_0" class="kitchen_deco" type="cylinder" fromto="-0.36 0.28 1.28 -0.40 0.28 1.28" size="0.008" material="kitchen_mat_steel"/>
      <geom name="fridge_handle_1_post_1" class="kitchen_deco" type="cylinder" fromto="-0.36 0.28 1.48 -0.40 0.28 1.48" size="0.008" material="kitchen_mat_steel"/>
    </body>

    <!-- table-top items (origins on the table surface z = -0.18) -->
    <body name="mug" pos="1.17 -0.16 -0.18" childclass="kitchen">
      <geom name="mug_body" type="cylinder" pos="0 0 0.048" size="0.04 0.048" material="kitchen_mat_mug"/>
      <geom name="mug_inside" class="kitchen_deco" type="cylinder" pos="0 0 0.0965" size="0.034 0.0006" material="kitchen_mat_inside"/>
      <geom name="mug_handle_0" class="kitchen_deco" type="capsule" fromto="0 -0.036 0.078 0 -0.066 0.072" size="0.007" material="kitchen_mat_mug"/>
      <geom name="mug_handle_1" class="kitchen_deco" type="capsule" fromto="0 -0.066 0.072 0 -0.066 0.030" size="0.007" material="kitchen_mat_mug"/>
      <geom name="mug_handle_2" class="kitchen_deco" type="capsule" fromto="0 -0.066 0.030 0 -0.036 0.022" size="0.007" material="kitchen_mat_mug"/>
    </body>
    <body name="bowl" pos="0.68 -0.40 -0.18" childclass="kitchen">
      <geom name="bowl_foot" type="cylinder" pos="0 0 0.006" size="0.045 0.006" material="kitchen_mat_bowl"/>
      <geom name="bowl_body" type="ellipsoid" pos="0 0 0.040" size="0.085 0.085 0.034" material="kitchen_mat_bowl"/>
      <geom name="bowl_rim" type="cylinder" pos="0 0 0.062" size="0.086 0.008" material="kitchen_mat_bowl"/>
      <geom name="bowl_inside" class="kitchen_deco" type="cylinder" pos="0 0 0.0705" size="0.076 0.0006" material="kitchen_mat_bowl_in"/>
    </body>
    <body name="bottle" pos="0.72 -0.06 -0.18" childclass="kitchen">
      <geom name="bottle_body" type="cylinder" pos="0 0 0.09" size="0.035 0.09" material="kitchen_mat_bottle"/>
      <geom name="bottle_shoulder" type="ellipsoid" pos="0 0 0.18" size="0.035 0.035 0.03" material="kitchen_mat_bottle"/>
      <geom name="bottle_neck" type="cylinder" pos="0 0 0.225" size="0.014 0.03" material="kitchen_mat_bottle"/>
      <geom name="bottle_cap" type="cylinder" pos="0 0 0.262" size="0.016 0.01" material="kitchen_mat_cap"/>
    </body>
  </worldbody>
</mujoco>
