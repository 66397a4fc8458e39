"""The Python front end's overhead, as ratios measured in one run (the machines are shared and noisy):

  render   Scene.render into NumPy (the arrays taken) over the same renders in a C++ loop
  env      best-first written in Python over GreenBoxSearchEnv over Scenario.run (the C++ loop),
           the same trials

    PYTHONPATH=build/python python3 -m seeksim.bench [--trials N] [--renders N] [--model DIR] [--json FILE]
"""

import argparse
import json
import os
import sys
import tempfile
import time

import seeksim
from seeksim.envs import likeliest


def bench_render(renders, width, height):
    scene = seeksim.Scene("st12_green_box", seed=1)
    scene.render(width=width, height=height)  # warm: textures uploaded, buffers made
    cpp, python = [], []
    for _ in range(3):  # interleaved rounds, the best of each
        cpp.append(scene.time_renders(width=width, height=height, count=renders))
        t0 = time.perf_counter()
        for _ in range(renders):
            f = scene.render(width=width, height=height)
            f.rgb, f.depth, f.labels
        python.append(time.perf_counter() - t0)
    return {"renders": renders, "width": width, "height": height, "cpp_render_ms": 1000 * min(cpp) / renders,
            "python_render_ms": 1000 * min(python) / renders, "render_ratio": min(python) / min(cpp)}


def bench_env(trials, model):
    settings = {"trials": trials}
    if model:
        settings["model"] = model
    scenario = seeksim.Scenario.load("st12_green_box", **settings)
    scenario.trial(0)  # the detector loaded and the scene made before timing
    env = seeksim.GreenBoxSearchEnv("st12_green_box", **settings)
    env.reset(options={"trial": 0})
    cpp, python = [], []
    for _ in range(2):
        t0 = time.perf_counter()
        scenario.run()
        cpp.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        for i in range(trials):
            obs, _ = env.reset(options={"trial": i})
            done = False
            while not done:
                obs, _, done, _, _ = env.step(likeliest(obs))
        python.append(time.perf_counter() - t0)
    return {"trials": trials, "cpp_run_s": min(cpp), "python_env_s": min(python), "env_ratio": min(python) / min(cpp)}


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m seeksim.bench", description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=10)
    parser.add_argument("--renders", type=int, default=50)
    parser.add_argument("--width", type=int, default=640)
    parser.add_argument("--height", type=int, default=480)
    parser.add_argument("--model", default="", help="a trained green-box detector (default: the cached one)")
    parser.add_argument("--json", default="", help="also write the figures as JSON")
    a = parser.parse_args(argv)
    if a.trials < 1 or a.renders < 1:
        parser.error("--trials and --renders must be >= 1")
    r = {"schema_version": 1, "git_revision": seeksim.git_revision}
    r.update(bench_render(a.renders, a.width, a.height))
    r.update(bench_env(a.trials, a.model))
    print(f"{'figure':<44} {'value':>10}  goal")
    print(f"{'C++ render, ms (' + str(a.width) + ' x ' + str(a.height) + ')':<44} {r['cpp_render_ms']:>10.2f}")
    print(f"{'Scene.render into NumPy, ms':<44} {r['python_render_ms']:>10.2f}")
    print(f"{'render ratio':<44} {r['render_ratio']:>10.3f}  <= 1.05")
    print(f"{'C++ run, s (' + str(a.trials) + ' trials)':<44} {r['cpp_run_s']:>10.2f}")
    print(f"{'Python best-first over GreenBoxSearchEnv, s':<44} {r['python_env_s']:>10.2f}")
    print(f"{'env ratio':<44} {r['env_ratio']:>10.3f}  <= 1.1")
    if a.json:
        directory = os.path.dirname(os.path.abspath(a.json))
        if os.path.exists(a.json) and not os.path.isfile(a.json):
            sys.exit(f"seeksim.bench: --json '{a.json}' is not a regular file")
        with tempfile.NamedTemporaryFile("w", dir=directory, delete=False, suffix=".tmp") as f:
            json.dump(r, f, indent=2)
            f.write("\n")
        os.replace(f.name, a.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
