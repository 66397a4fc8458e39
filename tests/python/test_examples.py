"""Every example beside the module runs and prints its table (scenarios/python/examples/)."""

import os
import pathlib
import subprocess
import sys

import pytest

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "scenarios" / "python" / "examples"


def run_example(name, *args, model=None, cwd=None):
    env = dict(os.environ)
    if model:
        env["SEEKSIM_MODEL"] = model
    r = subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)], capture_output=True, text=True, env=env, cwd=cwd)
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_every_example_is_tested():
    assert sorted(p.name for p in EXAMPLES.glob("*.py")) == ["active_view.py", "best_first.py", "opencv_detector.py", "random_policy.py", "render_frame.py", "sweep_max_depth.py"]


def test_render_frame(tmp_path):
    out = run_example("render_frame.py", "baxter_drawer", tmp_path / "frame.png", cwd=tmp_path)
    assert "left_wrist_camera, 320 x 240" in out and "cloud" in out


@pytest.mark.parametrize("name", ["active_view.py", "best_first.py", "opencv_detector.py", "random_policy.py", "sweep_max_depth.py"])
def test_search_examples(name, model):
    out = run_example(name, 2, model=model)
    lines = [l for l in out.splitlines() if l.strip()]
    assert len(lines) >= 3, out
