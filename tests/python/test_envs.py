"""GreenBoxSearchEnv: the Gymnasium API, ground truth only at the end, and a Python best-first over
it that gives, trial for trial, the outcomes of `seeksim run st12_green_box`."""

import json

import numpy as np
import pytest

import seeksim
from conftest import run_cli
from seeksim.envs import likeliest

TRIALS = 30


def play(env, index, choose):
    obs, info = env.reset(options={"trial": index})
    total, steps, terminated = 0.0, 0, False
    while not terminated:
        obs, reward, terminated, truncated, info = env.step(choose(obs))
        assert not truncated
        total += reward
        steps += 1
    return info, total, steps


def test_python_best_first_gives_the_outcomes_of_seeksim_run_trial_for_trial(cli, model, tmp_path):
    run_cli(cli, "run", "st12_green_box", "--trials", TRIALS, "--model", model, "--out", tmp_path)
    env = seeksim.GreenBoxSearchEnv("st12_green_box", model=model, trials=TRIALS)
    for i in range(TRIALS):
        info, total, _ = play(env, i, likeliest)
        cpp = json.load(open(tmp_path / f"trial_{i:04d}.json"))
        for key in ("status", "snapshots", "probability", "success", "present"):
            assert info[key] == cpp[key], (i, key, info[key], cpp[key])
        assert info.get("error_mm") == pytest.approx(cpp.get("error_mm")) if "error_mm" in cpp else "error_mm" not in info
        assert [s["outcome"] for s in info["steps"]] == [s["outcome"] for s in cpp["steps"]], i
        assert total == -cpp["snapshots"] + (env.success_reward if cpp["success"] else -env.failure_penalty)


def test_ground_truth_reaches_info_only_when_the_episode_ends(model):
    env = seeksim.GreenBoxSearchEnv("st12_green_box", model=model, trials=2)
    obs, info = env.reset()
    assert set(info) == {"trial", "seed"}
    assert obs["mask"].sum() == len(env.open_regions()) == 6 and obs["rgb"].shape == (env.height, env.width, 3)
    terminated = False
    while not terminated:
        obs, reward, terminated, _, info = env.step(likeliest(obs))
        if not terminated:
            assert "truth" not in info and "present" not in info and "success" not in info
            assert reward <= 0
    assert "present" in info and "success" in info
    with pytest.raises(RuntimeError, match="has ended"):
        env.step(0)
    obs, info = env.reset()
    assert info["trial"] == 1


def test_actions_and_spaces(model):
    env = seeksim.GreenBoxSearchEnv("st12_green_box", model=model, trials=1)
    assert env.action_space == {"type": "Discrete", "n": env.max_regions + 2}
    spaces = env.observation_space["spaces"]
    assert spaces["regions"]["shape"] == (env.max_regions, 6)
    assert spaces["rgb"]["shape"] == (env.height, env.width, 3)
    obs, _ = env.reset()
    with pytest.raises(ValueError, match="no such open region"):
        env.step(int(obs["mask"].sum()))
    obs, reward, terminated, _, info = env.step(env.ABSENT)
    assert terminated and info["status"] == "absent" and info["snapshots"] == 0
    with pytest.raises(ValueError, match="not one of the scenario's 1 trials"):
        env.reset(options={"trial": 1})


def test_a_random_policy_runs_to_the_end(model):
    env = seeksim.GreenBoxSearchEnv("st12_green_box", model=model, trials=2)
    rng = np.random.default_rng(4)
    info, _, steps = play(env, 0, lambda obs: int(rng.integers(int(obs["mask"].sum()))))
    assert steps >= 1 and info["status"] in ("found", "best_found", "absent", "budget_exhausted")
