#!/usr/bin/env python3
"""Writes a cut-out mask as an 8-bit greyscale PNG (standard library only).

usage: make-mask-texture.py OUT.png [--size N] [--cells C] [--radius R]

N x N texels: white (255, kept) with a round hole (0, cut out) in every cell
of a C x C grid, of radius R cells, and the middle row and column solid.
A material's map_d (scenes/lecture/35-shadow-map-cutout.json, alpha_mode "mask"): its
holes show in the object and in its shadow-map shadow.
"""
import argparse

from png_bytes import GREY, png_bytes


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out")
    parser.add_argument("--size", type=int, default=256)
    parser.add_argument("--cells", type=int, default=5)
    parser.add_argument("--radius", type=float, default=0.32)
    args = parser.parse_args()
    if args.size <= 0 or args.cells <= 0 or not 0 < args.radius < 0.5:
        parser.error("--size and --cells must be positive, --radius in (0, 0.5)")
    cell = args.size / args.cells
    middle = args.cells // 2
    rows = []
    for y in range(args.size):
        row = bytearray()
        for x in range(args.size):
            cx, cy = int(x / cell), int(y / cell)
            fx, fy = (x + 0.5) / cell - cx - 0.5, (y + 0.5) / cell - cy - 0.5
            hole = fx * fx + fy * fy < args.radius * args.radius and middle not in (cx, cy)
            row.append(0 if hole else 255)
        rows.append(bytes(row))
    with open(args.out, "wb") as f:
        f.write(png_bytes(rows, args.size, args.size, GREY))


if __name__ == "__main__":
    main()
