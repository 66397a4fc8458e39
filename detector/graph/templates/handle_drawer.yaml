# Seed 000 Table I: a drawer with a handle, seen as its top and a front
# (two nodes). Units: metres and degrees, base frame (z up).
target: handle_drawer
describer: drawer          # a match is a drawer: box pose, front normal, handle (target_describer.h)
placer: drawer_cabinet     # scenes place the Baxter's drawer cabinet (scenarios/setup/target_placer.h)
paper: {name: handle_box, table3_ms: [382.6, 28.0, 24.6, 19.3], table3_greedy_runs: 28}   # seed 000 Table III
nodes:
  top:
    constraints:
      - {type: size, length: [0.3, 0.7], width: [0.25, 0.6]}   # seed 000 VI.C
      - {type: orientation, direction: up, max_angle_deg: 15}
  front:
    constraints:
      - {type: size, length: [0.2, 0.7], width: [0.08, 0.6]}
      - {type: orientation, direction: horizontal, max_angle_deg: 15}
      - {type: has_handle, offset: [0.015, 0.07], length: [0.08, 0.35], max_width: 0.05, margin: 0.03, min_points: 10}
edges:
  - nodes: [top, front]
    constraints:
      - {type: pairwise_vertical, max_angle_deg: 15}
      - {type: convex_box, min_shared_boundary: 0.03, tolerance: 0.05}   # a top may overhang its front by a few cm
templates:
  - {name: top_front, nodes: [top, front], edges: [[top, front]]}
