# Seed 001 in the paper's conditions: the ST12 with a colour camera in its hand (ST-MC33-like, no depth)
# searches the 1.14 m square workspace for the green box at a random position and yaw, beside the clutter,
# under three luminosities, with the arm's reported pose off by 2 mm / 0.2 deg (best-first over regions,
# colour + shape + texture fused by the naive-Bayes network).
# Positions are metres in the ST12 base frame (x forward, y left, z up), angles degrees.
kind: green_box
seed: 1                      # every random draw of the trials comes from this seed
trials: 10                   # closed-loop trials (with box.positions: positions x luminosities by default)
absent_rate: 0.3             # fraction of trials without the box (they should end "absent")
policy: best-first           # best-first | lawnmower | random
detector: seeksim            # seeksim | paper (seed 001's own sensors as written: st12_paper)
# model: DIR                 # a trained detector (seeksim train-cpt --out); absent: the one trained for this
                             # build and camera on first use, kept in the cache (docs/scenarios.md)
success_error_mm: 10         # a found box counts within this distance (3D) of its true centre
camera:
  sensor: colour             # colour (the paper's ST-MC33: no depth reaches the detector) | rgbd
  width: 640
  height: 480
  sensor_noise: st_mc33      # none | xtion | st_mc33 (the webcam-class camera; the default for colour)
box:                         # positions: [[x, y, yaw_deg], ...]; absent = uniformly random, clear of clutter
  colour_jitter: 0           # each colour channel of the box scaled by U(1 - j, 1) per trial (j <= 0.5)
lighting:
  luminosities: [0.6, 1.0, 1.4]  # trial i under luminosities[i % 3]; or luminosity: [min, max], drawn per trial
clutter: true                # the scene's red, blue, yellow, card and white clutter stays in the workspace
lookalikes:
  count: [0, 0]              # how many objects of the box's colour and size each trial adds, drawn in [min, max]
  kinds: [tin, printed_box, bottle_pack]
occluder:
  present: false             # a low bench (30 x 20 cm board, 12 cm up) over part of the box
search:
  initial_split: [2, 3]      # rows (along y) x cols (along x): the paper's 6 first images
  max_depth: 3               # MAXDEPTH
  max_prob: 0.9              # MaxProbValue: FOUND at or above
  min_prob: 0.1              # MinProbValue: REJECT below
  region_prior: paper        # paper: prior / #splits, then the parent's posterior | fixed: 0.5 everywhere
  reject: region             # region: a REJECT drops the region | search: it ends the search "absent"
  found_at_max_depth: true   # a region at MAXDEPTH at or above MaxProbValue ends the search FOUND
  best_found_min_prob: 0.5   # queue empty: the best region at MAXDEPTH declares the box at or above this
                             # posterior, else "absent" (Algorithm 1 returns it whatever: 0)
  confirm_on_approach: true  # a FOUND stands only if the approach's views keep it at or above MaxProbValue
                             # | false: the approach only refines the position (section 7 read literally)
  sensor_order: true         # a look reads its sensors in the learned order and stops once its outcome is
                             # settled | false: every sensor on every candidate (slower; each look's outcome
                             # is the same, a FOUND's posterior may differ)
  max_snapshots: 80          # budget
  view_retries: 1            # another look at a region whose frame was lost or whose detection failed
arm:
  pose_error_mm: 2           # the arm's reported camera pose differs from the true one (per-axis sigma)
  pose_error_deg: 0.2
faults: {}                   # injected faults: depth_dropout, depth_noise_scale, colour_noise, luminosity,
                             # arm_position_mm, arm_angle_deg, dropped_frame, detector_exception
