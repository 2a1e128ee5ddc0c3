#!/usr/bin/env python3
"""The kernels' shape, measured: every bench scene at 16 and 8 lanes, and at 16 x 16 and 16 x 8 tiles.

For each scene, R interleaved rounds of `clraster bench` in each shape (every
shadow map rebuilt every frame, as bench/compare-peer's honest column):
16 lanes with 16 x 16 tiles (the default), 8 lanes (`--lanes 8`), and 16 x 8
tiles (`--tile-height 8`). ms/frame is the median over rounds of each round's
median frame, per stage too; a ratio to the default below 1 means that shape
is faster. The images are the same in every shape (ci.tile_size_lanes), so
this is a pure speed choice: RenderOptions::lanes = 0 and tile_height take the
shape this table found fastest on both kinds of CPU (docs/performance.md,
"Lane width and tile shape").

  python3 bench/kernel_shape.py --clraster build/clraster [--rounds 3] [--out FILE]
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import perf_common as pc  # noqa: E402

SHAPES = (("16 lanes", ("--lanes", "16")), ("8 lanes", ("--lanes", "8")),
          ("16x8 tiles", ("--lanes", "16", "--tile-height", "8")))
# Stages worth a column: what the lane width and the tile shape change most.
STAGES = ("raster", "shade", "shadow map", "setup")


def stage_ms(run, name):
    return sum(v for k, v in run["stages"].items() if k == name or k.startswith(name + " ") or k.startswith(name + ":"))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--clraster", default=os.path.join(pc.ROOT, "build", "clraster"))
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--frames", type=int, default=10)
    ap.add_argument("--warmup", type=int, default=3)
    ap.add_argument("--scenes", default=",".join(pc.SCENE_ORDER))
    ap.add_argument("--out", help="write the markdown table here")
    a = ap.parse_args()
    info = pc.machine_info(a.clraster)
    calib_before = pc.calibration_ratio()
    rows = []
    for name in [s.strip() for s in a.scenes.split(",") if s.strip()]:
        path = pc.bench_scene(name)
        if not os.path.exists(path):
            sys.exit(f"kernel_shape: no scene {path}")
        runs = {label: [] for label, _ in SHAPES}
        for _, args in SHAPES:  # fill the program caches first
            pc.clraster_bench(a.clraster, path, 1, 0, extra=(*args, "--rebuild-shadow-maps"))
        for r in range(a.rounds):
            order = SHAPES if r % 2 == 0 else tuple(reversed(SHAPES))
            for label, args in order:
                runs[label].append(pc.clraster_bench(a.clraster, path, a.frames, a.warmup,
                                                     extra=(*args, "--rebuild-shadow-maps")))
        med = {l: pc.median([x["wall_ms"] for x in runs[l]]) for l in runs}
        stages = {l: {s: pc.median([stage_ms(x, s) for x in runs[l]]) for s in STAGES} for l in runs}
        rows.append((name, med, stages))
        pc.log(f"kernel_shape: {name}: " + ", ".join(f"{l} {med[l]:.1f} ms" for l in med))
    calib_after = pc.calibration_ratio()
    base = SHAPES[0][0]
    others = [l for l, _ in SHAPES[1:]]
    lines = [f"{pc.machine_line(info)}; {a.rounds} interleaved rounds of {a.frames} frames, maps rebuilt; "
             f"calibration {calib_before:.2f} / {calib_after:.2f}", "",
             f"| scene | {base} ms | " + " | ".join(f"{l} ms | {l} / {base}" for l in others) + " | " +
             " | ".join(f"{s} ms ({', '.join(l for l, _ in SHAPES)})" for s in STAGES) + " |",
             "|---|---:|" + "---:|---:|" * len(others) + "---:|" * len(STAGES)]
    for name, med, stages in rows:
        cells = [f"{med[l]:.1f} | {med[l] / med[base]:.2f}" for l in others]
        scells = []
        for s in STAGES:
            vals = [stages[l][s] for l, _ in SHAPES]
            scells.append(" / ".join(f"{v:.1f}" for v in vals) if vals[0] > 0 else "-")
        lines.append(f"| {name} | {med[base]:.1f} | " + " | ".join(cells) + " | " + " | ".join(scells) + " |")
    text = "\n".join(lines) + "\n"
    print(text)
    if a.out:
        with pc.atomic_open(a.out) as f:
            f.write(text)


if __name__ == "__main__":
    main()
