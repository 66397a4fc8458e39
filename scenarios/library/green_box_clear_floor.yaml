# Easier: the floor without the clutter, the box at random.
kind: green_box
seed: 11
trials: 10
clutter: false
