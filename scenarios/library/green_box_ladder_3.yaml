# Rung 3 of the green-box difficulty ladder: rung 2 with a cluttered, unevenly lit room on one of four
# floors (beige, wood, lino, carpet). One or two
# look-alikes (the box's colour and size: a tin, a printed box, a bottle pack) and up to two green
# things that are not boxes (a ball, a cloth mat, a mug); up to two extra lamps aimed at random
# spots; a box that may be glossy; warmer light; more arm error.
kind: green_box
seed: 43
trials: 30
absent_rate: 0.3
camera:
  sensor: colour
  sensor_noise: st_mc33
box:
  colour_jitter: 0.1
lighting:
  luminosity: [0.5, 1.5]
lookalikes:
  count: [1, 2]
world:
  floors: [beige, wood, lino, carpet]
  green_things: [0, 2]
  lamps: [0, 2]
  box_specular: [0, 0.6]
  light_temperature_k: [3500, 6500]
  sun_tilt_deg: 40
arm:
  pose_error_mm: 3
  pose_error_deg: 0.3
