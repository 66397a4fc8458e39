# The kitchen's microwave for the interaction's world model (seed 000 section VII.A: "the microwave
# is detected using the same pipeline"): its front, a vertical surface of a microwave's size with a
# handle standing out of it. Units: metres and degrees, base frame (z up).
target: microwave
nodes:
  front:
    constraints:
      - {type: size, length: [0.3, 0.6], width: [0.18, 0.34]}
      - {type: orientation, direction: horizontal, max_angle_deg: 15}
      - {type: location, min: [0.3, -2.0, -0.9], max: [3.0, 2.0, 0.6]}
      - {type: has_handle, offset: [0.01, 0.045], length: [0.1, 0.25], max_width: 0.04, margin: 0.02, min_points: 8}
templates:
  - {name: front, nodes: [front]}
