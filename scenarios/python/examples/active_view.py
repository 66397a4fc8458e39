"""Choosing the Baxter's next view in Python (ActiveViewEnv): seed 000's second look (SecondLook,
the scenario's own policy), views drawn near the arm's home view only, and views from random eyes
around the home look point, on the same trials of a drawer scenario with the drawer absent in half
of them and frames dropped.

    PYTHONPATH=build/python python3 scenarios/python/examples/active_view.py [TRIALS]
"""

import sys

import numpy as np

import seeksim

trials = int(sys.argv[1]) if len(sys.argv) > 1 else 10
settings = dict(trials=trials, width=320, height=240, views=4, absent_rate=0.5)


def home_only(obs, info):
    return "home"


class RandomEyes:
    """Views from eyes drawn on a ring around the home look point, 0.6 to 1.2 m away and 0.1 to
    0.6 m above it, from a seeded generator."""

    def __init__(self, seed):
        self.rng = np.random.default_rng(seed)

    def __call__(self, obs, info):
        if info.get("result") is None:
            return "home"  # the trial's first view, as the other policies take it
        look = obs["home_look"]
        angle, distance, up = self.rng.uniform(-np.pi, np.pi), self.rng.uniform(0.6, 1.2), self.rng.uniform(0.1, 0.6)
        eye = look + np.array([distance * np.cos(angle), distance * np.sin(angle), up])
        return np.concatenate([eye, look])


env = seeksim.ActiveViewEnv("drawer_detection", **settings)
print(f"{'policy':<14} {'success':>7} {'present found':>13} {'absent clear':>12} {'views mean':>10} {'return mean':>11}")
for name, policy in (("second look", seeksim.SecondLook()), ("home only", home_only), ("random eyes", RandomEyes(5))):
    found = clear = present = views = 0
    returns = []
    for i in range(trials):
        obs, info = env.reset(options={"trial": i})
        total = 0.0
        while True:
            obs, reward, terminated, truncated, info = env.step(policy(obs, info))
            total += reward
            if terminated or truncated:
                break
        present += info["present"]
        found += info["present"] and info["success"]
        clear += (not info["present"]) and info["success"]
        views += info["views"]
        returns.append(total)
    print(f"{name:<14} {(found + clear) / trials:>7.2f} {found:>6} of {present:<4} {clear:>5} of {trials - present:<4} "
          f"{views / trials:>10.2f} {np.mean(returns):>11.1f}")
