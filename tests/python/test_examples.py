"""Every example in examples/python runs, at a small size, and writes what it says."""

import subprocess
import sys

from PIL import Image


def run(root, *args):
    r = subprocess.run([sys.executable, *map(str, args)], capture_output=True, text=True, cwd=root)
    assert r.returncode == 0, r.stdout + r.stderr
    return r


def test_render_scene(root, tmp_path):
    out = tmp_path / "default.png"
    run(root, root / "examples/python/render_scene.py", root / "scenes/default.json", out, "--width", 64, "--height", 36)
    assert Image.open(out).size == (64, 36)


def test_turntable(root, models, tmp_path):
    run(root, root / "examples/python/turntable.py", "--model", models / "spot.obj", "--frames", 4, "--size", 48,
        "--out", tmp_path)
    assert sorted(p.name for p in tmp_path.glob("frame-*.png")) == [f"frame-{i:03d}.png" for i in range(4)]
    gif = Image.open(tmp_path / "turntable.gif")
    assert gif.n_frames == 4 and gif.size == (48, 48)


def test_heightfield(root, tmp_path):
    out = tmp_path / "hf.png"
    run(root, root / "examples/python/heightfield.py", out, "--size", 64, "--grid", 24)
    assert Image.open(out).size == (64, 48)
