# Rung 2 of the green-box difficulty ladder: rung 1 with the webcam-class camera (st_mc33: noise and
# PSF fitted to real frames; lens distortion, vignetting, white balance, auto-exposure, MJPEG and
# motion blur) on a beige or a wooden floor, under lights that vary as rooms do: a luminosity drawn from a wide range, each
# light's colour temperature drawn per trial, the sun's direction tilted up to 30 degrees, and a box
# whose colour is jittered.
kind: green_box
seed: 42
trials: 30
absent_rate: 0.3
camera:
  sensor: colour
  sensor_noise: st_mc33
box:
  colour_jitter: 0.1
lighting:
  luminosity: [0.5, 1.5]
world:
  floors: [beige, wood]      # each trial lays one (the detector's background is trained on each)
  light_temperature_k: [4000, 6500]
  sun_tilt_deg: 30
arm:
  pose_error_mm: 2
  pose_error_deg: 0.2
