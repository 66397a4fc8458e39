# Seed 000: single-frame detection of the pointing hand and arm above the kitchen table (Table III's data).
kind: detection
target: pointing_hand
seed: 2
trials: 20
absent_rate: 0.25
