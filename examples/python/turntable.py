#!/usr/bin/env python3
"""A turntable of a shared model: N frames around it, as PNGs and an animated GIF.

The scene is uploaded once; every frame only moves the camera (Renderer.render_frame).

    .venv/bin/python examples/python/turntable.py --model ../shared/models/spot.obj --out turntable
"""

import argparse
import math
import pathlib

import numpy as np
from PIL import Image
from tqdm import tqdm

import clraster

HERE = pathlib.Path(__file__).resolve().parent
MODELS = HERE.parents[2] / "shared" / "models"


def fit_transform(model: pathlib.Path) -> dict:
    """translate/scale that put the model's bounding box at the origin, 1.2 units tall,
    standing on y = -0.55 (the floor)."""
    v = np.array([line.split()[1:4] for line in model.read_text().splitlines() if line.startswith("v ")],
                 dtype=np.float64)
    lo, hi = v.min(axis=0), v.max(axis=0)
    s = 1.2 / float(max(hi - lo))
    centre = (lo + hi) / 2
    return {"translate": [float(-centre[0] * s), float(-0.55 - lo[1] * s), float(-centre[2] * s)], "scale": s}


def scene_for(model: pathlib.Path, size: int) -> dict:
    return {
        "image": {"width": size, "height": size, "background": [0.06, 0.07, 0.09]},
        "camera": {"eye": [0, 0.6, 2.6], "target": [0, 0, 0], "fov_y": 40},
        "materials": {
            "clay": {"kd": [0.78, 0.56, 0.42], "ka": [0.78, 0.56, 0.42], "ks": 0.35, "ns": 40},
            "floor": {"kd": 0.6, "ka": 0.6},
        },
        "lights": [
            {"type": "ambient", "color": 0.12},
            {"type": "directional", "direction": [-0.5, -1.0, -0.6], "intensity": 0.9,
             "shadow": {"method": "map", "resolution": 1024, "pcf": 3}},
            {"type": "point", "position": [-2.0, 1.5, 2.0], "intensity": 2.5, "attenuation": [1, 0, 0.1]},
        ],
        "objects": [
            {"mesh": str(model.resolve()), "material": "clay", "normals": "area",
             "transform": fit_transform(model)},
            {"primitive": "plane", "size": [6, 6], "material": "floor", "transform": {"translate": [0, -0.55, 0]}},
        ],
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", type=pathlib.Path, default=MODELS / "spot.obj")
    ap.add_argument("--frames", type=int, default=36)
    ap.add_argument("--size", type=int, default=400)
    ap.add_argument("--out", type=pathlib.Path, default=pathlib.Path("turntable"))
    args = ap.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)

    doc = scene_for(args.model, args.size)
    renderer = clraster.Renderer()
    renderer.render(doc)  # compile, upload, first frame
    radius, height = 2.6, 0.6
    frames = []
    for i in tqdm(range(args.frames), desc="turntable", unit="frame"):
        angle = 2 * math.pi * i / args.frames
        camera = {"eye": [radius * math.sin(angle), height, radius * math.cos(angle)], "target": [0, 0, 0],
                  "fov_y": 40}
        image = renderer.render_frame(camera=camera)
        path = args.out / f"frame-{i:03d}.png"
        clraster.write_image(path, image, srgb=True)
        frames.append(Image.open(path).convert("RGB"))
    gif = args.out / "turntable.gif"
    frames[0].save(gif, save_all=True, append_images=frames[1:], duration=80, loop=0)
    print(f"{args.frames} frames in {args.out}/, {gif}")


if __name__ == "__main__":
    main()
