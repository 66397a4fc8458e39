"""A sweep over MAXDEPTH, the quadtree's depth (seed 001), printed as a table: the same trials at
each depth, from the scenario's seed.

    PYTHONPATH=build/python python3 scenarios/python/examples/sweep_max_depth.py [TRIALS]

SEEKSIM_MODEL names a trained detector (seeksim train-cpt --out); without it the detector this
build trains for the scenario is used (trained on first use, then cached).
"""

import os
import sys

import seeksim

trials = int(sys.argv[1]) if len(sys.argv) > 1 else 5
print(f"{'MAXDEPTH':>8} {'success':>7} {'snapshots median':>16} {'worst':>5} {'error mm median':>15} {'wall s/trial':>12}")
for depth in (2, 3, 4):
    r = seeksim.Scenario.load("st12_green_box", trials=trials, max_depth=depth, model=os.environ.get("SEEKSIM_MODEL")).run()
    print(f"{depth:>8} {r['success_rate']:>7.2f} {r['snapshots_present_median']:>16.1f} {r['snapshots_present_max']:>5.0f} "
          f"{r['error_mm_median']:>15.1f} {r['wall_s_per_trial']:>12.2f}")
