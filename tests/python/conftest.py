"""Fixtures of the Python tests: the seeksim CLI they compare against, and a small green-box model.

ctest runs them with PYTHONPATH at build/python, SEEKSIM_CLI at the build's CLI and
SEEKSIM_TEST_MODEL at a model its fixture trained once (tests/CMakeLists.txt); run by hand, the
model is trained here."""

import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("SEEKSIM_CLI")
    if not path:
        import seeksim

        path = seeksim.cli
    assert os.path.isfile(path), f"no seeksim CLI at {path}"
    return path


def run_cli(cli, *args, check=True):
    r = subprocess.run([cli, *map(str, args)], capture_output=True, text=True)
    if check:
        assert r.returncode == 0, f"seeksim {' '.join(map(str, args))}: {r.stderr}"
    return r


@pytest.fixture(scope="session")
def model(cli, tmp_path_factory):
    path = os.environ.get("SEEKSIM_TEST_MODEL")
    if path and os.path.isfile(os.path.join(path, "model.json")):
        return path
    out = tmp_path_factory.mktemp("model")
    run_cli(cli, "train-cpt", "--samples-per-class", 300, "--out", out)
    return str(out)


@pytest.fixture(scope="session")
def paper_model(cli, tmp_path_factory):
    """The paper profile's detector (seed 001's own sensors), small: 100 region samples a class."""
    out = tmp_path_factory.mktemp("paper_model")
    run_cli(cli, "train-cpt", "--detector", "paper", "--samples-per-class", 100, "--out", out)
    return str(out)
