"""ActiveViewEnv: the Baxter chooses its wrist camera's next view until the graph detector finds the
drawer. Seed 000's own policy written in Python over it (SecondLook) gives, trial for trial, the
trials of `seeksim run` on a detection scenario hard enough to need second looks (the drawer absent
in half the trials, frames dropped, the detector failing); ground truth reaches info only at the
end; bad actions raise."""

import json
import math

import numpy as np
import pytest

import seeksim
from conftest import run_cli

HARD = """kind: detection
target: handle_drawer
seed: 3
trials: 12
absent_rate: 0.5
width: 320
height: 240
sensor_noise: xtion
views: 4
second_look: true
faults: {dropped_frame: 0.25, detector_exception: 0.1}
"""


@pytest.fixture
def hard(tmp_path):
    path = tmp_path / "hard_detection.yaml"
    path.write_text(HARD)
    return str(path)


def play(env, policy, index):
    obs, info = env.reset(options={"trial": index})
    total, results = 0.0, []
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs, info))
        total += reward
        results.append(info["result"])
        if terminated or truncated:
            return info, total, results, terminated, truncated


def test_second_look_in_python_gives_the_trials_of_seeksim_run(cli, hard, tmp_path):
    run_cli(cli, "run", hard, "--json", tmp_path / "run.json")
    cpp = json.load(open(tmp_path / "run.json"))["runs"]
    env = seeksim.ActiveViewEnv(hard)
    policy = seeksim.SecondLook()
    seen = set()
    for i in range(env.scenario.trials):
        info, total, results, terminated, truncated = play(env, policy, i)
        c = cpp[i]
        for key in ("present", "success", "views", "lost_views", "views_to_detect", "detections"):
            assert info[key] == c[key], (i, key, info[key], c[key])
        assert info.get("error_mm") == pytest.approx(c["error_mm"]) if "error_mm" in c else "error_mm" not in info
        assert [m for m in info["messages"] if "second look" in m] == [m for m in c["messages"] if "second look" in m], i
        assert total == -c["views"] + (env.success_reward if c["success"] else -env.failure_penalty)
        assert terminated != truncated
        assert truncated == (c["views"] == 4 and c["detections"] == 0 and "stop" not in results)
        seen.update(results)
    # The scenario exercises every kind of view: scored, lost, and planned eyes out of reach.
    assert {"scored", "lost", "unreachable"} <= seen


def test_ground_truth_reaches_info_only_when_the_episode_ends(hard):
    env = seeksim.ActiveViewEnv(hard)
    obs, info = env.reset(options={"trial": 1})  # the drawer absent: second looks until the views are spent
    assert set(info) == {"trial", "seed"}
    assert obs["rgb"].shape == (240, 320, 3) and obs["depth"].shape == (240, 320)
    assert np.isnan(obs["depth"]).all() and obs["views_left"] == 4
    policy = seeksim.SecondLook()
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs, info))
        if terminated or truncated:
            break
        assert not {"present", "success", "error_mm", "messages"} & set(info)
        assert reward in (0.0, -1.0)
        if info["result"] == "scored":
            frame = env.frame()
            assert frame.rgb.shape == (240, 320, 3) and not frame.has_labels
            with pytest.raises(ValueError, match="no labels"):
                frame.labels
            assert obs["plan_mask"].sum() == len(info["next_view"]["eyes"]) if info["next_view"] else obs["plan_mask"].sum() == 0
    assert "present" in info and "success" in info and info["present"] is False
    with pytest.raises(RuntimeError, match="has ended"):
        env.step("home")


def test_actions_spaces_and_bad_actions(hard):
    env = seeksim.ActiveViewEnv(hard, max_steps=3)
    assert env.action_space["shape"] == (6,)
    spaces = env.observation_space["spaces"]
    assert spaces["plan_eyes"]["shape"] == (env.max_plan_eyes, 3) == (28, 3)
    assert spaces["rgb"]["shape"] == (240, 320, 3)
    obs, _ = env.reset(options={"trial": 0})
    with pytest.raises(ValueError, match="no next view is planned"):
        env.step(0)
    with pytest.raises(ValueError, match="'look' is not one"):
        env.step("look")
    with pytest.raises(ValueError, match="six numbers"):
        env.step([0.1, 0.2, 0.3])
    with pytest.raises(ValueError, match="must be finite"):
        env.step([math.nan, 0, 1, 0.8, 0, 0.7])
    # Far behind the Baxter: out of reach, no view taken and no cost; the third action truncates.
    away = np.concatenate([[-4.0, 0.0, 3.0], obs["home_look"]])
    for _ in range(2):
        obs, reward, terminated, truncated, info = env.step(away)
        assert info["result"] == "unreachable" and reward == 0 and not (terminated or truncated)
    obs, reward, terminated, truncated, info = env.step(away)
    assert truncated and not terminated and info["views"] == 0
    assert "truncated after 3 actions" in info["messages"][-2]
    obs, _ = env.reset(options={"trial": 0})
    obs, reward, terminated, truncated, info = env.step("stop")
    assert terminated and info["success"] == (not info["present"]) and reward in (100.0, -100.0)


def test_a_scenario_of_another_kind_is_refused(model):
    with pytest.raises(ValueError, match="of kind green_box, not detection"):
        seeksim.ActiveViewEnv("st12_green_box", model=model)
