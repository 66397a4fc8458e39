"""A random search policy in seeksim's closed loop: at each look, any open region, drawn from a
seeded generator. Compared with the scenario's own best-first on the same trials.

    PYTHONPATH=build/python python3 scenarios/python/examples/random_policy.py [TRIALS]

SEEKSIM_MODEL names a trained detector (seeksim train-cpt --out); without it the detector this
build trains for the scenario is used (trained on first use, then cached).
"""

import os
import sys

import numpy as np

import seeksim

trials = int(sys.argv[1]) if len(sys.argv) > 1 else 5
rng = np.random.default_rng(7)


def random_policy(search):
    return int(rng.integers(len(search["open"])))


scenario = seeksim.Scenario.load("st12_green_box", trials=trials, model=os.environ.get("SEEKSIM_MODEL"))
rows = [("best-first (C++)", scenario.run()), ("random (Python)", scenario.run(policy=random_policy))]
print(f"{'policy':<18} {'success':>7} {'false FOUND':>11} {'snapshots median':>16} {'error mm median':>15}")
for name, r in rows:
    print(f"{name:<18} {r['success_rate']:>7.2f} {r['false_found']:>11} {r['snapshots_present_median']:>16.1f} "
          f"{r['error_mm_median']:>15.1f}")
