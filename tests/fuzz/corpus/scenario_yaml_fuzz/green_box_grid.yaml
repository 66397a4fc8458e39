# Seed 001 section 6: the box at 6 positions of the workspace under 3 luminosities (18 trials).
kind: green_box
seed: 3
box:
  positions:
    - [0.35, 0.30, 0]
    - [0.40, -0.25, 30]
    - [-0.05, 0.42, 60]
    - [-0.40, 0.10, 90]
    - [-0.30, -0.38, 120]
    - [0.10, -0.45, 150]
lighting:
  luminosities: [0.6, 1.0, 1.4]
