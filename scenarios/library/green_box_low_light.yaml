# Harder: the lights at a quarter to two fifths of their strength, below the training luminosities (0.6-1.4).
kind: green_box
seed: 7
trials: 10
lighting:
  luminosity: [0.25, 0.4]
