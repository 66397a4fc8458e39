# Rung 4, the top of the green-box difficulty ladder: every camera and world effect at once. The
# webcam-class camera; any of five floors (beige, wood, carpet, lino, patterned tiles); the bench over part of the box; two or three look-alikes and up to three
# green things; colour jitter 0.15; a wide luminosity range; lamps, glossy box, warm to cold light
# and a low sun; 3 mm / 0.3 degrees of arm error.
kind: green_box
seed: 44
trials: 30
absent_rate: 0.3
camera:
  sensor: colour
  sensor_noise: st_mc33
box:
  colour_jitter: 0.15
lighting:
  luminosity: [0.4, 1.6]
lookalikes:
  count: [2, 3]
occluder:
  present: true
world:
  floors: [beige, wood, carpet, lino, pattern]
  green_things: [0, 3]
  lamps: [0, 2]
  box_specular: [0, 0.8]
  light_temperature_k: [3000, 7500]
  sun_tilt_deg: 50
arm:
  pose_error_mm: 3
  pose_error_deg: 0.3
