# Harder: the paper's conditions, a low bench over part of the box that hides some of it from the hand
# camera's views, the box's colour varying by up to 15% per channel, and up to one look-alike.
kind: green_box
seed: 13
trials: 10
absent_rate: 0.3
box:
  colour_jitter: 0.15
lighting:
  luminosities: [0.6, 1.0, 1.4]
lookalikes:
  count: [0, 1]
occluder:
  present: true
arm:
  pose_error_mm: 2
  pose_error_deg: 0.2
