#!/usr/bin/env python3
"""Cost of the light count: the bunny-phong bench scene at 1920x1080 with its
lights replaced by N point lights (plus the ambient), N = 1, 8, 64 by default,
each light another position on a ring above the bunny with its own colour, so
no two evaluations are alike. Every scene is run by `clraster bench`; the
table gives the median frame time, the shade stage's median device time, and
the cost per light (the slope of shade time against N between the first and
the last count); a linear cost in N shows as a constant per-light figure.

    python3 bench/light_count.py [--clraster BIN] [--counts 1,8,64] [--frames N]

Needs ../shared/models/stanford-bunny.obj (exits 0 with a message when absent).
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import perf_common  # noqa: E402  (atomic_open)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.path.normpath(os.path.join(ROOT, "..", "shared"))
BASE = os.path.join(SHARED, "bench-scenes", "bunny-phong.json")


def scene_with_lights(n):
    with open(BASE) as f:
        s = json.load(f)
    for o in s["objects"]:  # absolute mesh paths: the scene is written elsewhere
        o["mesh"] = os.path.normpath(os.path.join(os.path.dirname(BASE), o["mesh"]))
    lights = [{"type": "ambient", "color": 0.08}]
    for k in range(n):
        a = 2 * math.pi * k / n
        lights.append({"type": "point", "position": [3 * math.cos(a), 3.5, 3 * math.sin(a)],
                       "color": [0.6 + 0.4 * math.cos(a), 0.8, 0.6 + 0.4 * math.sin(a)],
                       "intensity": 14.0 / n})
    s["lights"] = lights
    return s


def bench(clraster, path, frames):
    out = subprocess.run([clraster, "bench", path, "--frames", str(frames), "--warmup", "2"],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if out.returncode != 0:
        sys.exit(f"light_count: clraster bench {path} failed:\n{out.stdout}")
    frame = re.search(r"^frames: .*median ([0-9.]+)", out.stdout, re.M)
    shade = re.search(r"^\s*shade\s+median\s+([0-9.]+)", out.stdout, re.M)
    if not frame or not shade:
        sys.exit(f"light_count: cannot parse the bench output:\n{out.stdout}")
    return float(frame.group(1)), float(shade.group(1))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--clraster", default=os.path.join(ROOT, "build", "rel", "clraster"))
    ap.add_argument("--counts", default="1,8,64")
    ap.add_argument("--frames", type=int, default=10)
    a = ap.parse_args()
    if not os.path.exists(os.path.join(SHARED, "models", "stanford-bunny.obj")):
        print("light_count: ../shared/models/stanford-bunny.obj is absent: nothing to run", file=sys.stderr)
        return 0
    counts = [int(c) for c in a.counts.split(",")]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in counts:
            path = os.path.join(tmp, f"bunny-{n}-lights.json")
            with perf_common.atomic_open(path) as f:
                json.dump(scene_with_lights(n), f)
            rows.append((n, *bench(a.clraster, path, a.frames)))
    print(f"# bunny-phong at 1920x1080, N point lights + ambient, {a.frames} frames each (median)")
    print(f"{'lights':>6} {'ms/frame':>10} {'shade ms':>10} {'shade ms/light':>15}")
    n0, _, s0 = rows[0]
    for n, ms, shade in rows:
        per = f"{(shade - s0) / (n - n0):15.3f}" if n != n0 else f"{'-':>15}"
        print(f"{n:6d} {ms:10.2f} {shade:10.2f} {per}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
