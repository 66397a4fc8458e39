"""Scenario: runs and trials equal the CLI's, settings are checked as its flags are, and a Python
search policy enters the closed loop."""

import json

import numpy as np
import pytest

import seeksim
from conftest import run_cli

KEYS = ("success_rate", "false_found", "false_absent", "trial_errors", "snapshots_present_median", "snapshots_present_max",
        "error_mm_median", "error_mm_p95", "policy", "seed", "trials")


def best_first(search):
    """Algorithm 2's choice, in Python: the likeliest open region, the first opened among equals."""
    regions = search["open"]
    best = max(range(len(regions)), key=lambda i: (regions[i].probability, -regions[i].id))
    return best


def test_run_gives_the_scorecard_seeksim_run_writes(cli, model, tmp_path):
    scenario = seeksim.Scenario.load("st12_green_box", model=model, trials=3)
    assert scenario.kind == "green_box" and scenario.trials == 3
    ours = scenario.run()
    run_cli(cli, "run", "st12_green_box", "--trials", 3, "--model", model, "--json", tmp_path / "run.json")
    theirs = json.load(open(tmp_path / "run.json"))
    for key in KEYS:
        assert ours[key] == theirs[key], key
    assert scenario.run(policy=best_first)["policy"] == "best_first"


def test_a_trial_alone_is_that_trial_of_the_run(model):
    scenario = seeksim.Scenario.load("st12_green_box", model=model, trials=3)
    record = scenario.trial(2)
    assert record["index"] == 2 and "status" in record and "steps" in record
    assert scenario.trial(2)["snapshots"] == record["snapshots"]
    with pytest.raises(ValueError, match="not one of its 3 trials"):
        scenario.trial(3)


def test_a_python_best_first_runs_the_trials_the_cpp_one_does(model):
    scenario = seeksim.Scenario.load("st12_green_box", model=model, trials=4)
    for i in range(4):
        cpp = scenario.trial(i)
        python = scenario.trial(i, policy=best_first)
        for key in ("status", "snapshots", "probability", "success"):
            assert python[key] == cpp[key], (i, key)
        assert [s["outcome"] for s in python["steps"]] == [s["outcome"] for s in cpp["steps"]]


def test_a_policy_that_raises_ends_the_run_with_an_error_naming_the_trial(model):
    scenario = seeksim.Scenario.load("st12_green_box", model=model, trials=2)

    def broken(search):
        return 1 // 0

    with pytest.raises(RuntimeError, match=r"trial 0 \(seed \d+\): the search policy raised ZeroDivisionError") as e:
        scenario.run(policy=broken)
    assert isinstance(e.value.__cause__, ZeroDivisionError)
    with pytest.raises(ValueError, match="search action 'north' is not one"):
        scenario.run(policy=lambda search: "north")
    with pytest.raises(ValueError, match="no such open region"):
        scenario.run(policy=lambda search: len(search["open"]))
    with pytest.raises(ValueError, match="is not one: give an open region's index"):
        scenario.run(policy=lambda search: 1.5)
    # The scenario's own policy again afterwards.
    assert scenario.run(trials=1)["policy"] == "best-first"


def test_a_policy_that_declares_ends_the_search(model):
    scenario = seeksim.Scenario.load("st12_green_box", model=model, trials=1)
    absent = scenario.trial(0, policy=lambda search: "absent")
    assert absent["status"] == "absent" and absent["snapshots"] == 0 and absent["message"] == "declared absent by the policy"
    early = scenario.trial(0, policy=lambda search: "found")
    assert early["status"] == "absent" and "no located look" in early["message"]

    def one_look_then_found(search):
        return 0 if search["result"]["looks"] == 0 else "found"

    once = scenario.trial(0, policy=one_look_then_found)
    assert once["snapshots"] >= 1 and len(once["steps"]) == 1


def test_search_options_are_the_trials(model):
    s = seeksim.Scenario.load("st12_green_box", model=model, max_depth=4, trials=1)
    assert s.search_options["max_depth"] == 4
    # Every field of the search's settings table, under its name.
    o = s.search_options
    assert (o["reject"], o["found_at_max_depth"], o["confirm_on_approach"]) == ("region", True, True)
    assert (o["initial_rows"], o["initial_cols"], o["region_prior"]) == (2, 3, "paper")
    assert s.search_options == s.begin_trial(0).search["options"]
    with pytest.raises(ValueError, match="only green_box scenarios"):
        seeksim.Scenario.load("drawer_detection").search_options


def test_the_papers_profile_runs_from_python_as_from_the_cli(cli, paper_model, tmp_path):
    scenario = seeksim.Scenario.load("st12_paper", model=paper_model, trials=2)
    o = scenario.search_options
    assert (o["found_at_max_depth"], o["confirm_on_approach"], o["best_found_min_prob"]) == (False, False, 0)
    ours = scenario.run()
    assert ours["detector_profile"] == "paper"
    run_cli(cli, "run", "st12_paper", "--trials", 2, "--model", paper_model, "--json", tmp_path / "run.json")
    theirs = json.load(open(tmp_path / "run.json"))
    for key in KEYS:
        assert ours[key] == theirs[key], key
    # A model of the other profile is refused, naming both.
    with pytest.raises(ValueError, match="paper"):
        seeksim.Scenario.load("st12_green_box", model=paper_model, trials=1).run()


def test_settings_are_checked_as_the_clis_flags_are(cli, model):
    with pytest.raises(ValueError) as e:
        seeksim.Scenario.load("st12_green_box", max_depth=99)
    r = run_cli(cli, "run", "st12_green_box", "--max-depth", 99, check=False)
    assert r.returncode != 0 and str(e.value).split(" [")[0] in r.stderr
    with pytest.raises(ValueError, match="'flavour' is not a setting"):
        seeksim.Scenario.load("st12_green_box", flavour=1)
    with pytest.raises(FileNotFoundError, match="neither a file nor a shipped scenario"):
        seeksim.Scenario.load("no_such_scenario")
    with pytest.raises(ValueError, match="only green_box and detection scenarios play a trial a step at a time"):
        seeksim.Scenario.load("pointing_heat_mug").begin_trial(0)
    with pytest.raises(ValueError, match="only green_box scenarios search regions"):
        seeksim.Scenario.load("drawer_detection").run(policy="random")


def test_a_python_detector_judges_every_look_in_the_closed_loop(model):
    scenario = seeksim.Scenario.load("st12_green_box", model=model, trials=2)
    calls = []

    def constant(frame, region):
        calls.append((frame.has_labels, frame.X_BC.copy(), region.depth))
        return {"given_present": 1.0, "given_absent": 1.0}

    r = scenario.run(detector=constant)
    assert r["detector"] == "constant" and r["trials"] == 2
    assert calls and not any(labels for labels, _, _ in calls)
    for _, X, _ in calls:
        assert np.allclose(X[:3, :3].T @ X[:3, :3], np.eye(3), atol=1e-9)
    # Evidence that says nothing leaves every region at its prior: nothing is declared.
    for i in range(2):
        assert scenario.trial(i, detector=constant)["status"] in ("absent", "budget_exhausted")
    assert scenario.run()["detector"] == "fusion"


def test_a_detector_that_raises_or_answers_badly_is_a_clear_error(model):
    scenario = seeksim.Scenario.load("st12_green_box", model=model, trials=1)

    def broken(frame, region):
        raise KeyError("no green here")

    with pytest.raises(RuntimeError, match=r"trial 0 \(seed \d+\): the detector raised KeyError") as e:
        scenario.run(detector=broken)
    assert isinstance(e.value.__cause__, KeyError)
    for bad, message in [
        (None, "must return a dict"),
        ({"given_present": 1.0}, "has no 'given_absent'"),
        ({"given_present": "high", "given_absent": 1.0}, "'given_present' must be a number"),
        ({"given_present": -1.0, "given_absent": 1.0}, "likelihoods must be finite and >= 0"),
        ({"given_present": float("nan"), "given_absent": 1.0}, "likelihoods must be finite"),
        ({"given_present": 1.0, "given_absent": 1.0, "estimate": (1, 2)}, "has 3 numbers, not 2"),
        ({"given_present": 1.0, "given_absent": 1.0, "estimate": "here"}, "the estimate must be"),
        ({"given_present": 1.0, "given_absent": 1.0, "estimate": (np.nan, 0, 0)}, "location must be finite"),
    ]:
        with pytest.raises(ValueError, match=message):
            scenario.run(detector=lambda frame, region, bad=bad: bad)
    trial = scenario.begin_trial(0, detector=broken)
    with pytest.raises(RuntimeError, match="green_box trial 0: the detector raised KeyError") as e:
        trial.act(0)
    assert isinstance(e.value.__cause__, KeyError)
