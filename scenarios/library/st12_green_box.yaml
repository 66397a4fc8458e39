# Seed 001: the ST12 with a camera in its hand searches the 1.14 m square workspace for the green box
# (best-first over quadtree regions, colour + shape + texture fused by the naive-Bayes network).
# Positions are metres in the ST12 base frame (x forward, y left, z up), angles degrees.
kind: green_box
seed: 1                      # every random draw of the trials comes from this seed
trials: 10                   # closed-loop trials (with box.positions: positions x luminosities by default)
absent_rate: 0.0             # fraction of trials without the box (they should end "absent")
policy: best-first           # best-first | lawnmower | random
model: out/green_box_model   # the trained detector (seeksim train-cpt --out)
success_error_mm: 10         # a found box counts within this distance of its true centre
camera:
  width: 640
  height: 480
  sensor_noise: none         # none | xtion (the paper's camera was a plain colour camera)
box:                         # positions: [[x, y, yaw_deg], ...]; absent = uniformly random, clear of clutter
  colour_jitter: 0           # each colour channel of the box scaled by U(1 - j, 1) per trial (j <= 0.5)
lighting:
  luminosity: [1.0, 1.0]     # each trial's light scale, uniform in [min, max]; or luminosities: [0.6, 1.0, 1.4]
clutter: true                # the scene's red, blue, yellow, card and white clutter stays in the workspace
distractor:
  present: false             # a second, plain green object at a random clear spot
occluder:
  present: false             # a low bench (30 x 20 cm board, 12 cm up) over part of the box
search:
  max_depth: 3               # MAXDEPTH
  max_prob: 0.9              # MaxProbValue: FOUND at or above
  min_prob: 0.1              # MinProbValue: REJECT below
  max_snapshots: 80          # budget
  view_retries: 1            # another look at a region whose frame was lost or whose detection failed
arm:
  pose_error_mm: 0           # the arm's reported camera pose differs from the true one (per-axis sigma)
  pose_error_deg: 0
faults: {}                   # injected faults: depth_dropout, depth_noise_scale, colour_noise, luminosity,
                             # arm_position_mm, arm_angle_deg, dropped_frame, detector_exception
