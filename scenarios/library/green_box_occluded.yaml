# Harder: a low bench stands over part of the box, hiding some of it from the hand camera's top-down
# views, and the box's colour varies by up to 15% per channel.
kind: green_box
seed: 13
trials: 10
box:
  colour_jitter: 0.15
occluder:
  present: true
