"""GraphDetector and FusionDetector on Frames: the records the CLI writes, and bad input."""

import json

import numpy as np
import pytest

import seeksim
from conftest import run_cli


def test_the_graph_detector_finds_what_seeksim_detect_finds(cli, tmp_path):
    frame = seeksim.Scene("baxter_drawer", seed=2).render(width=320, height=240)
    ours = seeksim.GraphDetector("handle_drawer").detect(frame)
    run_cli(cli, "detect", "--scene", "baxter_drawer", "--seed", 2, "--width", 320, "--height", 240, "--out", tmp_path)
    theirs = json.load(open(tmp_path / "detections.json"))
    assert len(ours["detections"]) >= 1
    assert ours["detections"] == theirs["detections"]
    assert ours["surfaces"] > 0 and ours["segment_ms"] > 0


def test_the_fusion_detector_judges_a_region_of_a_snapshot(model):
    scenario = seeksim.Scenario.load("st12_green_box", model=model, trials=4)
    detector = seeksim.FusionDetector(model)
    trial = scenario.begin_trial(0)
    region = trial.search["open"][0]
    trial.act(0)
    frame = trial.frame
    assert frame is not None and not frame.has_labels and not frame.has_depth
    judged = detector.judge(frame, centre=region.centre, half=region.half)
    assert set(judged) >= {"given_present", "given_absent", "scores", "candidates"}
    assert np.isfinite(judged["given_present"]) and np.isfinite(judged["given_absent"])
    assert judged["given_present"] >= 0 and judged["given_absent"] > 0
    assert detector.judge(frame, centre=region.centre, half=region.half) == judged
    with pytest.raises(ValueError, match="half extents must be positive"):
        detector.judge(frame, centre=(0, 0), half=(0, 0.1))
    with pytest.raises(ValueError, match="must be finite"):
        detector.judge(frame, centre=(np.nan, 0), half=(0.1, 0.1))


def test_bad_templates_and_models_raise(tmp_path):
    with pytest.raises(ValueError):
        seeksim.GraphDetector("no_such_template")
    bad = tmp_path / "bad.yaml"
    bad.write_text("nodes: [")
    with pytest.raises(ValueError, match="bad.yaml"):
        seeksim.GraphDetector(str(bad))
    with pytest.raises((ValueError, FileNotFoundError), match="model"):
        seeksim.FusionDetector(str(tmp_path / "none"))
    frame = seeksim.Frame(np.zeros((8, 8, 3), np.uint8), np.full((8, 8), np.nan, np.float32), np.array([[10.0, 0, 4], [0, 10, 4], [0, 0, 1]]))
    assert seeksim.GraphDetector("handle_drawer").detect(frame)["detections"] == []
