#!/usr/bin/env python3
"""A scene built from numpy arrays: a height field turned into triangles, lit and
rendered, no mesh file involved.

    .venv/bin/python examples/python/heightfield.py heightfield.png --size 480
"""

import argparse

import numpy as np

import clraster


def height_field(n: int) -> tuple[np.ndarray, np.ndarray]:
    """An n x n grid over [-1, 1]^2 with ridges: positions (N, 3), triangles (M, 3)."""
    xs = np.linspace(-1.0, 1.0, n)
    x, z = np.meshgrid(xs, xs)
    y = 0.18 * np.sin(5 * x) * np.cos(4 * z) + 0.25 * np.exp(-6 * (x * x + z * z))
    positions = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(n - 1), np.arange(n - 1))
    a = (j * n + i).ravel()
    b, c, d = a + 1, a + n + 1, a + n
    # counter-clockwise seen from above (+y)
    triangles = np.concatenate([np.stack([a, d, c], axis=1), np.stack([a, c, b], axis=1)])
    return positions, triangles


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("output")
    ap.add_argument("--size", type=int, default=480)
    ap.add_argument("--grid", type=int, default=160, help="vertices per side")
    args = ap.parse_args()

    scene = clraster.Scene({
        "image": {"width": args.size, "height": args.size * 3 // 4, "background": [0.55, 0.7, 0.9]},
        "camera": {"eye": [1.8, 1.3, 2.0], "target": [0, 0, 0], "fov_y": 42},
        "materials": {"terrain": {"kd": [0.35, 0.55, 0.25], "ka": [0.35, 0.55, 0.25], "ks": 0.1, "ns": 16}},
        "lights": [
            {"type": "ambient", "color": 0.25},
            {"type": "directional", "direction": [-1.0, -0.8, -0.3], "intensity": 1.0,
             "shadow": {"method": "map", "resolution": 2048, "pcf": 3}},
        ],
    })
    positions, triangles = height_field(args.grid)
    scene.add_mesh(positions, triangles, material="terrain", normal_weighting="angle")
    renderer = clraster.Renderer()
    image = renderer.render(scene)
    print(f"{len(triangles)} triangles, {image.shape[1]}x{image.shape[0]}: "
          f"{renderer.stats['frame']['device_ms']:.2f} ms of device time")
    clraster.write_image(args.output, image, srgb=True)


if __name__ == "__main__":
    main()
