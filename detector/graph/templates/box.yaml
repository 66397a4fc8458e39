# A box standing or lying on a support (a table, the floor): a flat rectangle of a box's size facing
# up (its top) or sideways (a side). A top and a side that meet at a convex edge are one box; a face
# seen alone is one too (the lone_ nodes carry the same constraints without the edge, since Algorithm
# 1 would drop a node shared with the pair wherever its partner is hidden). The rectangle's fill
# allows for a face partly hidden by what stands on it; its straight edges (the free outline along
# the smallest rectangle's sides) tell a box's face from a disc (a stool's seat, a bin's lid). No location constraint, so it runs on captured
# frames without a robot. Units: metres and degrees, base frame (z up).
target: box
nodes:
  top:
    constraints: &top_face
      - {type: orientation, direction: up, max_angle_deg: 20}
      - {type: size, length: [0.06, 0.5], width: [0.03, 0.4]}
      - {type: rectangle, min_fill: 0.85, min_rectangularity: 0.75, min_straight_edges: 0.7, occluder_distance: 0.01}
  side:
    constraints: &side_face
      - {type: orientation, direction: horizontal, max_angle_deg: 20}
      - {type: size, length: [0.06, 0.5], width: [0.03, 0.4]}
      - {type: rectangle, min_fill: 0.85, min_rectangularity: 0.75, min_straight_edges: 0.7, occluder_distance: 0.01}
  lone_top:
    constraints: *top_face
  lone_side:
    constraints: *side_face
edges:
  - nodes: [top, side]
    constraints:
      - {type: convex_box, min_shared_boundary: 0.03, tolerance: 0.03}
templates:
  - {name: top_side, nodes: [top, side], edges: [[top, side]]}
  - {name: top, nodes: [lone_top]}
  - {name: side, nodes: [lone_side]}
