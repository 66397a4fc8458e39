# Seed 000: the Baxter's wrist camera (Xtion model) looks at the drawer cabinet, moved, turned and scaled at
# random (as in the Table III dataset); the graph detector must find the drawer within 5 cm of its top centre.
kind: detection
target: handle_drawer        # handle_drawer | pointing_hand
seed: 1
trials: 20
absent_rate: 0.0             # fraction of trials with the cabinet out of view (no drawer should be reported)
width: 640
height: 480
sensor_noise: xtion          # none | xtion
# order: orders/handle_drawer.json   # a learned check order (seeksim table3 --orders-out); absent = the template's order
views: 3                     # views per trial: a lost frame is retried from a new view, up to this many
second_look: true            # a view that finds nothing is followed by one from where its scene graph points
faults: {}                   # as in green-box scenarios
