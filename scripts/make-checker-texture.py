#!/usr/bin/env python3
"""Writes a checkerboard texture as an 8-bit RGB PNG (standard library only).

usage: make-checker-texture.py OUT.png [--size N] [--checks C] [--colors grey|uv]

N x N texels, C x C checks alternating two sRGB greys (230 and 25), so the
texture shows aliasing (nearest, bilinear), blur (trilinear) and anisotropic
sharpness on a floor seen at a grazing angle (scenes/checker-floor.json).
--colors uv tints the light checks by where they are (red grows with u,
green with v, blue falls with u), so a model's texture layout and its
orientation can be read off a render (examples/textured-spot/).
"""
import argparse

from png_bytes import RGB, png_bytes


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out")
    parser.add_argument("--size", type=int, default=1024)
    parser.add_argument("--checks", type=int, default=32)
    parser.add_argument("--colors", choices=("grey", "uv"), default="grey")
    args = parser.parse_args()
    if args.size <= 0 or args.checks <= 0 or args.size % args.checks:
        parser.error("--size must be a positive multiple of --checks")
    cell = args.size // args.checks
    dark = bytes([25, 25, 25])

    def light(cx, cy):  # cy counts from the top row (v = 1) down
        if args.colors == "grey":
            return bytes([230, 230, 230])
        u, v = cx / max(args.checks - 1, 1), 1.0 - cy / max(args.checks - 1, 1)
        return bytes([int(70 + 180 * u), int(70 + 180 * v), int(250 - 150 * u)])

    rows = []
    for cy in range(args.checks):  # one row of texels per row of checks, repeated over the check's height
        row = b"".join((light(cx, cy) if (cx + cy) % 2 == 0 else dark) * cell for cx in range(args.checks))
        rows += [row] * cell
    with open(args.out, "wb") as f:
        f.write(png_bytes(rows, args.size, args.size, RGB))


if __name__ == "__main__":
    main()
