# Seed 001: the workspace without the box; every trial should end "absent" after few snapshots.
kind: green_box
seed: 5
trials: 10
absent_rate: 1.0
