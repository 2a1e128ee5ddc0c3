"""Errors, statistics, threads, memory and comparison through the Python module."""

import json
import resource
import threading

import numpy as np
import pytest

import clraster

SMALL = {
    "image": {"width": 48, "height": 32},
    "camera": {"eye": [0, 1.5, 3], "target": [0, 0, 0]},
    "materials": {"white": {"kd": [0.9, 0.9, 0.9]}, "glass": {"kd": [0.2, 0.4, 0.9], "alpha": 0.5}},
    "lights": [{"type": "point", "position": [1, 3, 2]}],
    "objects": [{"primitive": "sphere", "material": "white"}],
}


def test_scene_error_carries_file_path_and_reason(renderer):
    bad = json.loads(json.dumps(SMALL))
    bad["lights"][0]["cutoff"] = 5
    with pytest.raises(clraster.SceneError) as e:
        renderer.render(bad)
    assert isinstance(e.value, ValueError)
    assert (e.value.file, e.value.path) == ("<dict>", "lights[0].cutoff")
    assert "point light" in e.value.reason and "\n" not in str(e.value)


def test_scene_error_from_a_file_names_the_file(tmp_path, renderer):
    path = tmp_path / "broken.json"
    path.write_text('{"format": "clraster-scene/1", "image": {"width": 0, "height": 2}}')
    with pytest.raises(clraster.SceneError) as e:
        renderer.render(path)
    assert e.value.file.endswith("broken.json") and e.value.path == "image.width"


def test_override_errors_name_the_override(renderer):
    with pytest.raises(clraster.SceneError) as e:
        renderer.render(SMALL, overrides={"render.samples": 3})
    assert e.value.path == "render.samples"


def test_bad_numpy_meshes_are_scene_errors():
    scene = clraster.Scene(SMALL)
    p = np.zeros((3, 3), np.float32)
    with pytest.raises(clraster.SceneError, match="past the 3 positions"):
        scene.add_mesh(p, [[0, 1, 3]])
    with pytest.raises(clraster.SceneError, match="not a finite number"):
        scene.add_mesh([[0, 0, 0], [1, 0, 0], [0, np.nan, 0]], [[0, 1, 2]])
    with pytest.raises(clraster.SceneError, match="unknown material 'gold'"):
        scene.add_mesh(p, [[0, 1, 2]], material="gold")
    with pytest.raises(clraster.SceneError, match="singular"):
        scene.add_mesh(p, [[0, 1, 2]], transform=np.zeros((4, 4)) + np.diag([0, 0, 0, 1]))
    with pytest.raises(clraster.SceneError, match=r"\(N, 3\)"):
        scene.add_mesh(np.zeros((3, 2)), [[0, 1, 2]])


def test_device_errors_are_their_own_type():
    with pytest.raises(clraster.DeviceError, match="no OpenCL device matches"):
        clraster.Renderer(device="no-such-device-anywhere")


def test_memory_limit_is_a_budget_checked_before_the_render(tmp_path):
    scene = clraster.Scene({"image": {"width": 40, "height": 30}, "camera": {"eye": [0, 2, 4], "target": [0, 0, 0]},
                            "materials": {"clay": {"kd": [0.8, 0.6, 0.5]}},
                            "lights": [{"type": "directional", "direction": [-1, -2, -1]}]})
    scene.add_mesh([[-1, 0, -1], [1, 0, -1], [0, 0, 1]], [[0, 2, 1]], material="clay")
    with pytest.raises(clraster.OutOfMemoryError, match=r"the largest is buffer .*sized by") as e:
        clraster.Renderer(memory_limit="1K").render(scene)
    assert isinstance(e.value, MemoryError) and isinstance(e.value, clraster.Error)
    assert e.value.budget == 1024 and e.value.needed > 1024
    assert clraster.Renderer(memory_limit=e.value.needed).render(scene).shape == (30, 40, 3)
    for bad in ("0", "1.5G", "lots", 0, -1, True):
        with pytest.raises(ValueError):
            clraster.Renderer(memory_limit=bad)
    with pytest.raises(ValueError, match="above memory_limit"):
        clraster.Renderer(memory_limit="1M", oit_memory_mib=2)


def test_devices_lists_a_cpu_device():
    devices = clraster.devices()
    assert any(d["cpu"] and d["int64_atomics"] for d in devices), devices


def test_stats_follow_the_schema_of_the_cli(root, run_cli, renderer, tmp_path):
    renderer.render(SMALL)
    stats = renderer.stats
    assert stats["schema"] == clraster.STATS_SCHEMA == "clraster-stats/1"
    assert {s["stage"] for s in stats["stages"]} >= {"vertex", "setup", "bin", "raster", "shade", "output"}
    assert stats["frame"]["device_ms"] > 0 and stats["counters"]["triangles_in"] > 0
    scene = tmp_path / "small.json"
    scene.write_text(json.dumps(dict(SMALL, format="clraster-scene/1")))
    run_cli("render", scene, "-o", tmp_path / "x.png", "--stats-json", tmp_path / "stats.json")
    cli_stats = json.loads((tmp_path / "stats.json").read_text())
    assert set(cli_stats) == set(stats) and set(cli_stats["counters"]) == set(stats["counters"])
    assert cli_stats["counters"]["triangles_in"] == stats["counters"]["triangles_in"]


def test_aov_and_transparency(renderer):
    scene = json.loads(json.dumps(SMALL))
    scene["objects"].append({"primitive": "cube", "material": "glass", "transform": {"translate": [0.5, 0, 1]}})
    normal = renderer.render(scene, aov="normal")
    colour = renderer.render(scene)
    assert not np.array_equal(normal, colour)
    assert renderer.stats["counters"]["oit_stored"] > 0


def test_two_renderers_in_two_threads_give_the_images_of_one(root):
    scenes = [root / "scenes/default.json", root / "scenes/lecture/14-spot-lights.json"]
    alone = [clraster.Renderer().render(s, width=64, height=36) for s in scenes]
    got = [None, None]

    def work(i):
        r = clraster.Renderer()
        for _ in range(3):
            got[i] = r.render(scenes[i], width=64, height=36)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for a, b in zip(alone, got):
        assert np.array_equal(a, b)


def rss_mib() -> float:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * resource.getpagesize() / 2**20


def test_a_renderer_reused_over_500_frames_does_not_grow():
    r = clraster.Renderer()
    r.render(SMALL)
    rss = {}
    for frame in range(1, 501):
        angle = frame * 0.05
        r.render_frame(camera={"eye": [3 * np.sin(angle), 1.5, 3 * np.cos(angle)], "target": [0, 0, 0]})
        _ = r.stats
        if frame in (50, 500):
            rss[frame] = rss_mib()
    assert rss[500] - rss[50] < 5.0, rss


def test_compare_identical_and_different_images(tmp_path):
    a = np.random.default_rng(1).random((20, 30, 3), dtype=np.float32)
    same = clraster.compare(a, a)
    assert same["rmse"] == 0 and same["psnr"] == float("inf") and same["ssim"] == pytest.approx(1.0)
    b = a.copy()
    b[5, 5] += 0.5
    diff = clraster.compare(a, b)
    assert diff["max_abs"] == pytest.approx(0.5) and diff["pixels_over"] == 1
    clraster.write_image(tmp_path / "a.exr", a)
    assert clraster.compare(tmp_path / "a.exr", a)["rmse"] == 0
    b[0, 0, 0] = np.nan
    assert clraster.compare(a, b)["nan_b"] == 1


def test_write_and_read_images_round_trip(tmp_path):
    a = np.linspace(0, 1, 2 * 3 * 3, dtype=np.float32).reshape(2, 3, 3)
    clraster.write_image(tmp_path / "a.exr", a)
    assert np.array_equal(clraster.read_image(tmp_path / "a.exr"), a)
    clraster.write_image(tmp_path / "a.png", a)
    assert np.abs(clraster.read_image(tmp_path / "a.png") - a).max() <= 0.5 / 255 + 1e-7
    with pytest.raises(clraster.Error, match="a.png"):
        clraster.read_image(tmp_path / "missing" / "a.png")


def test_cli_writes_the_image_to_stdout(root, cli, renderer, tmp_path):
    import subprocess

    scene = root / "scenes/default.json"
    r = subprocess.run([str(cli), "render", str(scene), "-o", "-", "--format", "exr", "--width", "40", "--height", "24"],
                       capture_output=True)
    assert r.returncode == 0, r.stderr
    (tmp_path / "piped.exr").write_bytes(r.stdout)
    assert np.array_equal(clraster.read_image(tmp_path / "piped.exr"), renderer.render(scene, width=40, height=24))
    usage = subprocess.run([str(cli), "render", str(scene), "-o", "-"], capture_output=True, text=True)
    assert usage.returncode == 2 and "--format" in usage.stderr and usage.stdout == ""
    mismatch = subprocess.run([str(cli), "render", str(scene), "-o", str(tmp_path / "a.png"), "--format", "exr"],
                              capture_output=True, text=True)
    assert mismatch.returncode == 1 and "disagrees" in mismatch.stderr


def test_lane_width_and_tile_height_change_no_pixel(renderer):
    # The CLI's --lanes and --tile-height: another shape of the kernels' work,
    # the same image (the suite's ci.tile_size_lanes checks the covering scenes).
    scene = json.loads(json.dumps(SMALL))
    scene["objects"].append({"primitive": "plane", "size": [4, 4], "material": "white"})
    base = renderer.render(scene)
    assert renderer.stats["lanes"] == 16
    narrow = clraster.Renderer(lanes=8, tile_height=8)
    image = narrow.render(scene)
    assert narrow.stats["lanes"] == 8
    assert np.array_equal(image, base) and image.max() > 0.0


@pytest.mark.parametrize("option", [{"lanes": 4}, {"lanes": True}, {"tile_height": 32}, {"lanes": "16"}])
def test_lane_width_and_tile_height_outside_eight_or_sixteen_are_value_errors(option):
    with pytest.raises(ValueError, match="must be 8 or 16"):
        clraster.Renderer(**option)
