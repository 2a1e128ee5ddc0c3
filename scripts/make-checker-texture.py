#!/usr/bin/env python3
"""Writes a checkerboard texture as an 8-bit RGB PNG (standard library only).

usage: make-checker-texture.py OUT.png [--size N] [--checks C]

N x N texels, C x C checks alternating two sRGB greys (230 and 25), so the
texture shows aliasing (nearest, bilinear), blur (trilinear) and anisotropic
sharpness on a floor seen at a grazing angle (scenes/checker-floor.json).
"""
import argparse

from png_bytes import RGB, png_bytes


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out")
    parser.add_argument("--size", type=int, default=1024)
    parser.add_argument("--checks", type=int, default=32)
    args = parser.parse_args()
    if args.size <= 0 or args.checks <= 0 or args.size % args.checks:
        parser.error("--size must be a positive multiple of --checks")
    cell = args.size // args.checks
    light, dark = bytes([230, 230, 230]), bytes([25, 25, 25])
    rows = []
    for y in range(args.size):
        row = bytearray()
        for x in range(args.size):
            row += light if (x // cell + y // cell) % 2 == 0 else dark
        rows.append(bytes(row))
    with open(args.out, "wb") as f:
        f.write(png_bytes(rows, args.size, args.size, RGB))


if __name__ == "__main__":
    main()
