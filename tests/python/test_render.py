"""The module renders what the CLI renders, bit for bit, and a numpy-built
scene renders what the equivalent JSON scene does."""

import json

import numpy as np
import pytest

import clraster

# Scenes that together need most program variants: Phong/Gouraud/flat, point,
# directional and spot lights, shadow maps, volumes, planar, transparency.
SCENES = [
    "scenes/default.json",
    "scenes/lecture/14-spot-lights.json",
    "scenes/lecture/20-shadow-hard-point.json",
    "scenes/lecture/22-shadow-planar.json",
    "scenes/lecture/26-glass-spheres.json",
]


@pytest.mark.parametrize("scene", SCENES)
def test_same_image_as_the_cli(root, run_cli, renderer, tmp_path, scene):
    exr = tmp_path / "cli.exr"
    run_cli("render", root / scene, "-o", exr, "--width", 96, "--height", 54)
    cli = clraster.read_image(exr)
    img = renderer.render(root / scene, width=96, height=54)
    assert img.shape == (54, 96, 3) and img.dtype == np.float32
    assert np.isfinite(img).all()
    assert np.array_equal(img.view(np.uint32), cli.view(np.uint32)), "not bit-identical to the CLI's EXR"


def test_dict_scene_with_overrides_equals_the_file_with_set(root, run_cli, renderer, tmp_path):
    path = root / "scenes/default.json"
    doc = json.loads(path.read_text())
    exr = tmp_path / "cli.exr"
    run_cli("render", path, "-o", exr, "--width", 64, "--height", 36, "--set", "render.samples=4")
    img = renderer.render(doc, width=64, height=36, overrides={"render.samples": 4})
    assert np.array_equal(img, clraster.read_image(exr))


def test_quality_preset_matches_the_cli(root, run_cli, renderer, tmp_path):
    path = root / "scenes/lecture/20-shadow-hard-point.json"
    exr = tmp_path / "cli.exr"
    run_cli("render", path, "-o", exr, "--width", 64, "--height", 36, "--quality", "draft")
    img = renderer.render(path, width=64, height=36, quality="draft")
    assert np.array_equal(img, clraster.read_image(exr))


def test_render_frame_with_another_camera_equals_a_fresh_render(root, renderer):
    path = root / "scenes/default.json"
    doc = json.loads(path.read_text())
    camera = dict(doc["camera"], eye=[1.5, 2.5, 5.0])
    renderer.render(path, width=80, height=45)
    moved = renderer.render_frame(camera=camera)
    doc["camera"] = camera
    fresh = clraster.Renderer().render(doc, width=80, height=45)
    assert np.array_equal(moved, fresh)
    assert not np.array_equal(moved, renderer.render_frame())  # back to the scene's own camera


def grid(n: int):
    """An n x n grid of quads over [-1, 1]^2 at z = 0, with a bump, as arrays and as OBJ text."""
    xs = np.linspace(-1.0, 1.0, n + 1, dtype=np.float32)
    x, y = np.meshgrid(xs, xs)
    z = 0.3 * np.exp(-4.0 * (x * x + y * y))
    positions = np.stack([x, y, z], axis=-1).reshape(-1, 3).astype(np.float32)
    tris = []
    for j in range(n):
        for i in range(n):
            a, b, c, d = j * (n + 1) + i, j * (n + 1) + i + 1, (j + 1) * (n + 1) + i + 1, (j + 1) * (n + 1) + i
            tris += [(a, b, c), (a, c, d)]
    triangles = np.array(tris, dtype=np.uint32)
    lines = [f"v {p[0]!r} {p[1]!r} {p[2]!r}" for p in positions.tolist()]
    lines += [f"f {t[0] + 1} {t[1] + 1} {t[2] + 1}" for t in triangles.tolist()]
    return positions, triangles, "\n".join(lines) + "\n"


BASE = {
    "image": {"width": 72, "height": 54},
    "camera": {"eye": [0.4, -2.2, 2.6], "target": [0, 0, 0.1], "up": [0, 0, 1]},
    "materials": {"clay": {"kd": [0.8, 0.55, 0.4], "ks": [0.4, 0.4, 0.4], "ns": 24}},
    "lights": [
        {"type": "ambient", "color": [0.1, 0.1, 0.1]},
        {"type": "point", "position": [1.5, -1.0, 2.5]},
    ],
}


@pytest.mark.parametrize("shading", ["phong", "gouraud", "flat"])
def test_numpy_mesh_renders_as_the_same_mesh_from_an_obj_file(tmp_path, renderer, shading):
    positions, triangles, obj = grid(12)
    (tmp_path / "grid.obj").write_text(obj)
    doc = dict(BASE, objects=[{"mesh": "grid.obj", "material": "clay", "shading": shading, "normals": "area"}])
    scene_file = tmp_path / "grid.json"
    scene_file.write_text(json.dumps(dict(doc, format="clraster-scene/1")))
    from_file = renderer.render(scene_file)
    scene = clraster.Scene(BASE).add_mesh(positions, triangles, material="clay", shading=shading,
                                          normal_weighting="area")
    from_numpy = renderer.render(scene)
    assert from_numpy.std() > 0.01  # something is drawn and lit
    assert np.array_equal(from_numpy, from_file)


def test_numpy_mesh_with_a_transform_equals_the_json_transform(tmp_path, renderer):
    positions, triangles, obj = grid(6)
    (tmp_path / "grid.obj").write_text(obj)
    t = {"translate": [0.2, -0.1, 0.0], "scale": [0.7, 0.7, 0.7]}
    doc = dict(BASE, format="clraster-scene/1",
               objects=[{"mesh": "grid.obj", "material": "clay", "normals": "area", "transform": t}])
    (tmp_path / "s.json").write_text(json.dumps(doc))
    m = np.diag([0.7, 0.7, 0.7, 1.0])
    m[:3, 3] = [0.2, -0.1, 0.0]
    scene = clraster.Scene(BASE).add_mesh(positions, triangles, material="clay", transform=m)
    assert np.array_equal(renderer.render(scene), renderer.render(tmp_path / "s.json"))
