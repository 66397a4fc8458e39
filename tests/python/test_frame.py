"""Scene and Frame: renders equal the CLI's files, arrays share the frame's memory, bad input raises."""

import json
import threading

import numpy as np
import pytest

import seeksim
from conftest import run_cli
from png import read_png


def test_a_render_is_the_frame_seeksim_render_writes(cli, tmp_path):
    scene = seeksim.Scene("baxter_drawer", seed=3)
    frame = scene.render(width=160, height=120)
    run_cli(cli, "render", "--scene", "baxter_drawer", "--seed", 3, "--width", 160, "--height", 120, "--out", tmp_path)
    assert np.array_equal(frame.rgb, read_png(tmp_path / "rgb.png"))
    depth_mm = np.where(np.isfinite(frame.depth), np.round(frame.depth * 1000.0), 0).astype(np.uint16)
    assert np.array_equal(depth_mm, read_png(tmp_path / "depth.png"))
    assert np.array_equal((frame.geom_labels + 1).astype(np.uint16), read_png(tmp_path / "labels.png"))
    camera = json.load(open(tmp_path / "camera.json"))
    assert np.allclose(frame.K, np.array(camera["K"]))
    assert np.allclose(frame.X_BC, np.array(camera["X_BC"]))
    assert frame.camera == camera["camera"]


def test_arrays_share_the_frames_memory_and_keep_it_alive():
    frame = seeksim.Scene("st12_green_box").render(width=64, height=48, noise="none")
    rgb, again = frame.rgb, frame.rgb
    assert rgb.shape == (48, 64, 3) and rgb.dtype == np.uint8
    assert frame.depth.shape == (48, 64) and frame.depth.dtype == np.float32
    assert frame.labels.shape == (48, 64) and frame.labels.dtype == np.int32
    assert np.shares_memory(rgb, again)
    assert not rgb.flags.writeable
    with pytest.raises(ValueError):
        rgb[0, 0, 0] = 1
    copy = rgb.copy()
    del frame, again
    assert np.array_equal(rgb, copy)  # the array keeps the frame alive


def test_the_cloud_is_the_valid_depth_back_projected():
    frame = seeksim.Scene("baxter_drawer").render(width=80, height=60, noise="none")
    cloud = frame.cloud()
    assert cloud.dtype == np.float32 and cloud.shape == (int(np.isfinite(frame.depth).sum()), 3)
    assert np.all(np.isfinite(cloud))
    # Optical frame: z is the depth.
    assert np.allclose(np.sort(cloud[:, 2]), np.sort(frame.depth[np.isfinite(frame.depth)]), atol=1e-5)
    base = frame.cloud("base")
    R, t = frame.X_BC[:3, :3], frame.X_BC[:3, 3]
    assert np.allclose(base, cloud @ R.T + t, atol=1e-4)
    with pytest.raises(ValueError, match="'camera' or 'base'"):
        frame.cloud("world")


def test_a_frame_from_a_users_arrays_is_checked():
    rgb = np.zeros((4, 5, 3), dtype=np.uint8)
    depth = np.ones((4, 5), dtype=np.float32)
    K = np.array([[100.0, 0, 2], [0, 100.0, 1.5], [0, 0, 1]])
    f = seeksim.Frame(rgb, depth, K)
    assert f.width == 5 and f.height == 4 and not f.has_labels
    with pytest.raises(ValueError, match="rgb must be of dtype uint8, not float64"):
        seeksim.Frame(rgb.astype(np.float64), depth, K)
    with pytest.raises(ValueError, match="depth must be of dtype float32"):
        seeksim.Frame(rgb, depth.astype(np.float64), K)
    with pytest.raises(ValueError, match="rgb must have 3 dimensions, not 2"):
        seeksim.Frame(rgb[:, :, 0], depth, K)
    with pytest.raises(ValueError, match="last dimension must be 3, not 4"):
        seeksim.Frame(np.zeros((4, 5, 4), dtype=np.uint8), depth, K)
    with pytest.raises(ValueError, match="rgb is 5 x 4 pixels but depth 4 x 4"):
        seeksim.Frame(rgb, depth[:, :4], K)
    with pytest.raises(ValueError, match="is empty"):
        seeksim.Frame(np.zeros((0, 5, 3), dtype=np.uint8), depth[:0], K)
    with pytest.raises(ValueError, match="K must be"):
        seeksim.Frame(rgb, depth, np.eye(3) * -1)
    with pytest.raises(ValueError, match="rigid transform"):
        seeksim.Frame(rgb, depth, K, X_BC=np.full((4, 4), np.nan))
    with pytest.raises(TypeError):
        seeksim.Frame("rgb", depth, K)
    with pytest.raises(ValueError, match="no labels"):
        _ = f.labels


def test_bad_scenes_cameras_and_presets_raise_the_clis_messages(cli, tmp_path):
    with pytest.raises(FileNotFoundError, match="neither a shipped scene"):
        seeksim.Scene("no_such_scene")
    bad = tmp_path / "bad.xml"
    bad.write_text("<mujoco><worldbody><geom")
    with pytest.raises(ValueError) as e:
        seeksim.Scene(str(bad))
    r = run_cli(cli, "render", "--scene", bad, "--camera", "c", "--out", tmp_path / "o", check=False)
    assert r.returncode != 0 and str(e.value).split(" [")[0] in r.stderr
    scene = seeksim.Scene("baxter_drawer")
    with pytest.raises(ValueError) as e:
        scene.render(camera="no_such_camera")
    r = run_cli(cli, "render", "--scene", "baxter_drawer", "--camera", "no_such_camera", "--out", tmp_path / "o", check=False)
    assert r.returncode != 0 and str(e.value).split(" [")[0] in r.stderr
    with pytest.raises(ValueError, match="no_such_preset"):
        scene.render(noise="no_such_preset")
    with pytest.raises(ValueError):
        scene.render(width=0)


def test_a_closed_scene_raises():
    with seeksim.Scene("st12_green_box") as scene:
        scene.render(width=32, height=24)
    assert scene.closed
    with pytest.raises(RuntimeError, match="closed"):
        scene.render()
    with pytest.raises(RuntimeError, match="closed"):
        _ = scene.cameras


def test_two_threads_render_two_scenes():
    def frames(name):
        scene = seeksim.Scene(name, seed=5)
        return [scene.render(width=64, height=48).rgb.copy() for _ in range(3)]

    alone = {name: frames(name) for name in ("baxter_drawer", "st12_green_box")}
    together, errors = {}, []

    def work(name):
        try:
            together[name] = frames(name)
        except Exception as e:  # noqa: BLE001 - reported below
            errors.append(e)

    threads = [threading.Thread(target=work, args=(n,)) for n in alone]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    for name in alone:
        assert all(np.array_equal(a, b) for a, b in zip(alone[name], together[name]))
