# Rung 1 of the green-box difficulty ladder (rungs 1-4, README's table): the paper's world seen by a
# perfect camera. The ST12's hand camera renders a pinhole image with no noise, blur, lens or
# exposure; the box lies at a random position and yaw beside the clutter under the paper's three
# luminosities, with the paper's arm error. Each rung keeps what the one below has and adds to it.
kind: green_box
seed: 41
trials: 30
absent_rate: 0.3
camera:
  sensor: colour
  sensor_noise: none         # a perfect camera
lighting:
  luminosities: [0.6, 1.0, 1.4]
arm:
  pose_error_mm: 2
  pose_error_deg: 0.2
