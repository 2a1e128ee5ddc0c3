#!/usr/bin/env python3
"""Render a scene file to a numpy array and save it (PNG, sRGB-encoded for viewing).

    .venv/bin/python examples/python/render_scene.py scenes/default.json default.png --width 640 --height 360
"""

import argparse

import numpy as np

import clraster


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scene")
    ap.add_argument("output")
    ap.add_argument("--width", type=int)
    ap.add_argument("--height", type=int)
    ap.add_argument("--samples", type=int, help="supersampling: 1, 4 or 16")
    ap.add_argument("--quality", choices=clraster.quality_presets())
    args = ap.parse_args()

    renderer = clraster.Renderer()
    image = renderer.render(args.scene, width=args.width, height=args.height, samples=args.samples,
                            quality=args.quality)
    stats = renderer.stats
    print(f"{image.shape[1]}x{image.shape[0]}, mean {float(np.mean(image)):.4f}: "
          f"{stats['frame']['device_ms']:.2f} ms of device time, {stats['compile']['ms']:.0f} ms compiling "
          f"on {renderer.device}")
    clraster.write_image(args.output, image, srgb=True)


if __name__ == "__main__":
    main()
