# As pointing_heat_mug, with the world model from the robot's own perception (seed 000 section VII.A):
# before the person comes, the robot looks at the shelf (the microwave, by the graph pipeline's
# microwave template) and at the table (the tabletop plane and the objects on it, by clustering).
# Times are simulated seconds, positions metres in the Baxter base frame (x forward, y left, z up).
kind: interaction
scene: baxter_pointing
seed: 7
camera:                        # the wrist camera's view (the arm moves there first); 0.9-1.1 m from the forearm,
                               # beyond the Xtion's 0.8 m minimum range
  eye: [0.50, 0.42, 0.78]
  look_at: [1.15, 0.24, -0.08]
sensor_noise: xtion            # none | xtion
width: 640
height: 480
frame_rate_hz: 15              # camera frames per simulated second
duration_s: 9
world_model: detection         # ground_truth | detection
perception:
  map: [shelf, fridge]         # static objects known from a stored map (no detector for them)
  views:                       # looked at first; then the camera view above
    - {eye: [0.55, 0.0, 0.45], look_at: [1.55, -0.55, -0.05]}   # the shelf with the microwave
  front_depths: {microwave: 0.34}   # m, behind the detected front (a front does not show its depth)
table: table                   # the static object whose top is the plane the dragged object moves on
objects:
  static: [table, shelf, microwave, fridge]
  tabletop: [mug, bowl, bottle] # what can be selected and dragged
areas:                         # dragging an object here and holding it emits <verb the object>
  - {object: microwave, verb: heat, margin: 0.08}
  - {object: fridge, verb: chill, margin: 0.08}
  - {object: shelf, verb: put away}
interaction:                   # planner::InteractionOptions (these are the defaults)
  select_s: 1.0                # pointing at one object before it is selected (state 2, red)
  confirm_s: 2.0               # more pointing before it is confirmed (states 3, 4)
  dwell_s: 1.0                 # inside one area before the command (state 5)
  max_ray_distance: 0.12       # m from an object's centre to the ray
  max_gap_s: 0.35              # missed detections this long do not break a selection
  drag_smoothing_s: 0.2        # the dragged position is the median of this window's ray hits
hand:
  jitter: {position_m: 0.002, angle_deg: 0.2}   # seeded, per frame
  keyframes:                   # minimum-jerk motion between them; omitted fields keep the previous values
    - {t: 0.0, wrist: [1.20, 0.38, 0.04], point_at: [0.60, 0.05, -0.18], wrist_deg: 14, finger_deg: 0}
    - {t: 1.0, point_at: mug}
    - {t: 4.6, point_at: mug}
    - {t: 6.2, point_at: [1.62, -0.58, -0.18]}   # the microwave's footprint on the tabletop plane
    - {t: 9.0, point_at: [1.62, -0.58, -0.18]}
expect:
  command: "<heat the mug>"
