"""Seed 001's best-first search (Algorithm 2's choice), written in Python over GreenBoxSearchEnv:
each step looks at the open region of highest priority. The outcomes are those of
`seeksim run st12_green_box` for the same trials.

    PYTHONPATH=build/python python3 scenarios/python/examples/best_first.py [TRIALS]

SEEKSIM_MODEL names a trained detector (seeksim train-cpt --out); without it the detector this
build trains for the scenario is used (trained on first use, then cached).
"""

import os
import sys

import seeksim

trials = int(sys.argv[1]) if len(sys.argv) > 1 else 5
env = seeksim.GreenBoxSearchEnv("st12_green_box", trials=trials, model=os.environ.get("SEEKSIM_MODEL"))


def likeliest(obs):
    n = int(obs["mask"].sum())
    return max(range(n), key=lambda i: (obs["regions"][i, 5], -obs["region_ids"][i]))


print(f"{'trial':>5} {'present':>7} {'status':>16} {'snapshots':>9} {'error mm':>8} {'return':>7}")
for i in range(trials):
    obs, info = env.reset(options={"trial": i})
    ret, done = 0.0, False
    while not done:
        obs, reward, done, _, info = env.step(likeliest(obs))
        ret += reward
    error = f"{info['error_mm']:.1f}" if "error_mm" in info else "-"
    print(f"{i:>5} {str(info['present']):>7} {info['status']:>16} {info['snapshots']:>9} {error:>8} {ret:>7.0f}")
