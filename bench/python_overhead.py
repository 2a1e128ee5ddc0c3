#!/usr/bin/env python3
"""What the Python module adds to a frame: the same scene rendered in a frame
loop by `clraster bench` (C++) and by clraster.Renderer.render_frame (Python),
interleaved in rounds, medians of per-frame wall time.

Python's frame is render_frame(camera=...) returning the (H, W, 3) array: the
camera dict is validated, the frame rendered and read back (the C++ time of
that, RenderStats' frame wall time, is reported too), the array wrapped
without a copy. The CLI's frame loop reads back only its last frame, so the
third column, Python's time minus the C++ render_frame time inside it, is the
module's own overhead.

    .venv/bin/python bench/python_overhead.py [--scene ../shared/bench-scenes/bunny-phong.json] [--rounds 3]
"""

import argparse
import pathlib
import re
import statistics
import subprocess
import time

import clraster

ROOT = pathlib.Path(__file__).resolve().parents[1]


def cli_frame_ms(cli: pathlib.Path, scene: pathlib.Path, frames: int) -> float:
    out = subprocess.run([str(cli), "bench", str(scene), "--frames", str(frames)], capture_output=True, text=True,
                         check=True).stdout
    return float(re.search(r"median ([0-9.]+) ms/frame wall", out).group(1))


def python_frame_ms(renderer, camera: dict, frames: int) -> tuple[float, float]:
    wall, inner = [], []
    for _ in range(frames):
        t0 = time.perf_counter()
        renderer.render_frame(camera=camera)
        wall.append(1000 * (time.perf_counter() - t0))
        inner.append(renderer.stats["frame"]["wall_ms"])
    return statistics.median(wall), statistics.median(inner)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scene", type=pathlib.Path, default=ROOT.parent / "shared/bench-scenes/bunny-phong.json")
    ap.add_argument("--cli", type=pathlib.Path, default=ROOT / "build/clraster")
    ap.add_argument("--frames", type=int, default=30)
    ap.add_argument("--rounds", type=int, default=3)
    args = ap.parse_args()
    import json

    camera = json.loads(args.scene.read_text())["camera"]
    renderer = clraster.Renderer()
    renderer.render(args.scene)
    rows = []
    for r in range(args.rounds):
        cli = cli_frame_ms(args.cli, args.scene, args.frames)
        py, inner = python_frame_ms(renderer, camera, args.frames)
        rows.append((cli, py, inner))
        print(f"round {r + 1}: CLI {cli:.2f} ms/frame, Python {py:.2f} ms/frame "
              f"(C++ render_frame inside it {inner:.2f} ms)")
    cli, py, inner = (statistics.median(c) for c in zip(*rows))
    print(f"\n| scene | CLI frame loop ms | Python render_frame ms | C++ inside it ms | Python's own ms |")
    print(f"|---|---:|---:|---:|---:|")
    print(f"| {args.scene.stem} | {cli:.2f} | {py:.2f} | {inner:.2f} | {py - inner:.2f} |")


if __name__ == "__main__":
    main()
