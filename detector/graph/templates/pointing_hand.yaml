# Seed 000 Table II: a forearm (its sleeve's top) and the back of a pointing
# hand (two nodes). Units: metres and degrees, base frame (z up). The
# location cuboid is the space above the kitchen table of baxter_pointing
# (table top at z = -0.18): no arm lies on the floor or flies at the ceiling.
target: pointing_hand
describer: pointing_hand   # a match is a pointing hand: fingertip and arm direction
placer: hand               # scenes place the scripted hand and arm
paper: {name: pointing_hand, table3_ms: [43.2, 8.1, 8.8, 8.1], table3_greedy_runs: 21}    # seed 000 Table III
nodes:
  arm:
    constraints:
      - {type: size, length: [0.12, 0.45], width: [0.04, 0.11]}
      - {type: location, min: [0.3, -0.9, -0.15], max: [1.5, 0.9, 0.45]}
  hand:
    constraints:
      - {type: location, min: [0.3, -0.9, -0.15], max: [1.5, 0.9, 0.45]}
      - {type: size, length: [0.11, 0.24], width: [0.05, 0.11]}
      # The back of the palm (0.09 x 0.08 m) with the index finger (0.09 x 0.019 m) along one side;
      # not convex (solidity about 0.7 where a board's is near 1).
      - type: hand_shape
        outline: [[0.005, -0.04], [0.095, -0.04], [0.095, 0.0175], [0.183, 0.0175],
                  [0.183, 0.0365], [0.095, 0.0365], [0.095, 0.04], [0.005, 0.04]]
        min_overlap: 0.7
        max_solidity: 0.85
edges:
  - nodes: [arm, hand]
    constraints:
      - {type: hand_arm_relationship, gap: [-0.03, 0.2], max_offset: 0.08, max_angle_deg: 50}
templates:
  - {name: arm_hand, nodes: [arm, hand], edges: [[arm, hand]]}
