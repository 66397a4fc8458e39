# Harder: a second, plain green object (the look-alike tin) lies in the workspace beside the clutter.
kind: green_box
seed: 9
trials: 10
lookalikes:
  count: [1, 1]
  kinds: [tin]
