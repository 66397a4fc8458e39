# A cupboard's door or front with a bar handle, as real frames show them: an upright plane (doors side
# by side are often one segment) with a bar darker than the door on it. Its handle is found by colour
# (has_handle by: colour): 3-4 m away a Kinect's depth steps (2-4 cm) hide a bar's relief, which the
# depth search of handle_drawer needs. The bar stands vertically (a hinged door's) or horizontally (a
# drawer's or a flap's) and alone on the door: a gap between doors or a frame's edge runs on past any
# piece of it. No location constraint, so it runs on captured frames without a robot. Units: metres
# and degrees, base frame (z up).
target: cupboard_door
nodes:
  door:
    constraints:
      - {type: orientation, direction: horizontal, max_angle_deg: 15}
      - {type: size, length: [0.3, 3.5], width: [0.2, 2.5]}
      - {type: has_handle, by: colour, length: [0.06, 0.35], max_width: 0.04, margin: 0.02, min_contrast: 0.08, direction: any}
templates:
  - {name: door, nodes: [door]}
