# Seed 001's own method in the paper's world, the baseline seeksim's profile is compared with (issue 38):
# the paper's sensors (detector: paper: Algorithm 3's candidates, SVM colour thresholds, SIFT good
# matches in place of SURF, SQDIFF templates, equation 4's background, triangle similarity), trained as
# section 6 did (6 arm positions, 3 luminosities, no look-alikes, plain counts), and Algorithms 1-2 as
# the paper runs them: UNKNOWN at MAXDEPTH, bestFound returned whatever its posterior, and an approach
# that refines the position without questioning the FOUND. Where the literal text contradicts the
# paper's own figures the figures are followed: a REJECT drops its region (Table 4's "absent: 6 images"
# needs it), not the whole search.
# Positions are metres in the ST12 base frame (x forward, y left, z up), angles degrees.
kind: green_box
detector: paper              # seeksim | paper
seed: 1                      # every random draw of the trials comes from this seed
trials: 10                   # closed-loop trials
absent_rate: 0.3             # fraction of trials without the box (they should end "absent")
policy: best-first           # best-first | lawnmower | random
success_error_mm: 10         # a found box counts within this distance (3D) of its true centre
camera:
  sensor: colour             # the paper's ST-MC33: no depth reaches the detector
  width: 640
  height: 480
  sensor_noise: st_mc33
lighting:
  luminosities: [0.6, 1.0, 1.4]  # trial i under luminosities[i % 3]: the paper's 3 luminosities
clutter: true
lookalikes:
  count: [0, 0]
occluder:
  present: false
search:
  initial_split: [2, 3]      # the paper's 6 first images
  max_depth: 3               # MAXDEPTH
  max_prob: 0.9              # MaxProbValue
  min_prob: 0.1              # MinProbValue
  region_prior: paper        # prior / #splits, then the parent's posterior
  reject: region             # the figures' reading (see above); search: Algorithm 1's text
  found_at_max_depth: false  # Algorithm 2 line 8: UNKNOWN at MAXDEPTH, whatever the posterior
  best_found_min_prob: 0     # Algorithm 1 returns bestFound whatever its posterior
  confirm_on_approach: false # section 7: the approach refines the 3D position only
  sensor_order: false        # Algorithm 2 reads colour, shape and texture on every look
  max_snapshots: 80
  view_retries: 1
arm:
  pose_error_mm: 2
  pose_error_deg: 0.2
faults: {}
