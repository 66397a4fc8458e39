# Harder: a second, plain green object (a round tin) lies in the workspace beside the clutter.
kind: green_box
seed: 9
trials: 10
distractor:
  present: true
