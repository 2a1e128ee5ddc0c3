#!/usr/bin/env python3
"""Shadow methods against the exact shadow: the visibility mask of the point
light of bunny-shadow (the Stanford bunny on a floor, 1920x1080) from each
method and setting beside the exact ray-cast mask of the reference renderer,
and each setting's time.

    python3 bench/shadow_mask_error.py [--clraster BIN] [--frames N] [--out DIR] [--quick]

For each setting, `clraster render --aov shadow` writes the light's visibility
(docs/aov.md) and `clraster reference --aov shadow` the exact one (shadow rays
at the sample centres). A pixel is shadowed when its visibility is below 0.5.
Area lights (N point samples over 1 x 1, each sample with its own map or
volume) are compared with the reference's exact visibility for the same N
samples. The table gives the pixels whose mask differs from the exact mask, split into
those within 2 pixels of the exact shadow boundary and those farther away (a
wrong shadow, acne or a light leak), the exact boundary length in pixels, and
`clraster bench --rebuild-shadow-maps` median ms per frame and the shadow
pass's median device ms (the spot light's shadow is switched off, so the
frame has this one shadow method), and the RMSE of the visibility itself. Needs ../shared/models, numpy and oiiotool.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENE = os.path.normpath(os.path.join(ROOT, "..", "shared", "bench-scenes", "bunny-shadow.json"))
BASE_SETS = ["lights[3].shadow.method=none"]


def settings(quick):
    out = [("planar", ["lights[1].shadow.method=planar", "lights[1].shadow.plane=[0,1,0,0]"])]
    for res in ([512, 2048] if quick else [512, 1024, 2048, 4096, 8192]):
        for pcf in ([1] if quick else [1, 3]):
            out.append((f"map {res} pcf {pcf}", ["lights[1].shadow.method=map", f"lights[1].shadow.resolution={res}",
                                                 f"lights[1].shadow.pcf={pcf}"]))
    out.append(("volume", ["lights[1].shadow.method=volume"]))
    for n in ([4] if quick else [4, 16]):
        area = f'lights[1].shadow.area={{"size":[1,1],"samples":{n}}}'
        out.append((f"area {n} map 1024", ["lights[1].shadow.method=map", "lights[1].shadow.resolution=1024", area]))
        out.append((f"area {n} volume", ["lights[1].shadow.method=volume", area]))
    return out


def reference_sets(sets):
    """The settings that change the exact shadow: the area light's samples."""
    return [x for x in sets if ".area=" in x]


def run(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if p.returncode != 0:
        sys.exit(f"shadow_mask_error: {' '.join(cmd)} failed:\n{p.stdout}")
    return p.stdout


def sets_args(sets):
    return [a for s in BASE_SETS + sets for a in ("--set", s)]


def read_exr_r(exr, w, h, tmp):
    """The R channel of an EXR, exactly (oiiotool --dumpdata of a one-channel copy;
    its 16-bit PGM export is not reproducible from run to run here)."""
    one = os.path.join(tmp, "r.exr")
    run(["oiiotool", exr, "--ch", "R", "-o", one])
    text = subprocess.run(["oiiotool", "--dumpdata:C=v", one], stdout=subprocess.PIPE, check=True).stdout
    values = re.findall(rb"\*/ \{ ([-+0-9.eEinfa]+)", text)
    if len(values) != w * h:
        sys.exit(f"shadow_mask_error: {exr}: {len(values)} values, expected {w * h}")
    return np.array([float(v) for v in values]).reshape(h, w)


def boundary(mask):
    b = np.zeros_like(mask)
    b[:, 1:] |= mask[:, 1:] != mask[:, :-1]
    b[:, :-1] |= mask[:, 1:] != mask[:, :-1]
    b[1:, :] |= mask[1:, :] != mask[:-1, :]
    b[:-1, :] |= mask[1:, :] != mask[:-1, :]
    return b


def dilate(m, r):
    out = m.copy()
    for dy in range(-r, r + 1):
        for dx in range(-r, r + 1):
            out |= np.roll(np.roll(m, dy, 0), dx, 1)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--clraster", default=os.path.join(ROOT, "build", "rel", "clraster"))
    ap.add_argument("--frames", type=int, default=5)
    ap.add_argument("--out", default=None, help="keep the EXRs here")
    ap.add_argument("--quick", action="store_true", help="512 and 2048 maps, PCF 1 only")
    a = ap.parse_args()
    if not os.path.exists(SCENE) or not os.path.exists(os.path.join(ROOT, "..", "shared", "models")):
        print("shadow_mask_error: ../shared/bench-scenes or ../shared/models is absent: nothing to run", file=sys.stderr)
        return 0
    with tempfile.TemporaryDirectory() as tmp:
        out = a.out or tmp
        os.makedirs(out, exist_ok=True)
        refs = {}

        def exact(sets):  # (visibility, mask, boundary, near-boundary) of the reference, per area setting
            key = tuple(reference_sets(sets))
            if key not in refs:
                ref_exr = os.path.join(out, "reference-shadow-%d.exr" % len(refs))
                run([a.clraster, "reference", SCENE, "--aov", "shadow", "-o", ref_exr] + sets_args(list(key)))
                vis = read_exr_r(ref_exr, 1920, 1080, tmp)
                edge = boundary(vis < 0.5)
                refs[key] = (vis, vis < 0.5, edge, dilate(edge, 2))
            return refs[key]

        _, ref, edge, _ = exact([])
        print(f"# bunny-shadow 1920x1080, point light's visibility mask vs the exact ray-cast mask; "
              f"exact boundary {int(edge.sum()):,} pixels, exact shadow {int(ref.sum()):,} pixels (hard light)")
        print(f"{'setting':<18} {'ms/frame':>9} {'shadow ms':>10} {'wrong px':>9} {'near edge':>10} "
              f"{'elsewhere':>10} {'wrong/edge':>11} {'vis RMSE':>9}")
        for name, sets in settings(a.quick):
            ref_vis, ref, edge, near = exact(sets)
            exr = os.path.join(out, name.replace(" ", "-") + ".exr")
            run([a.clraster, "render", SCENE, "--aov", "shadow", "-o", exr] + sets_args(sets))
            vis = read_exr_r(exr, 1920, 1080, tmp)
            mask = vis < 0.5
            wrong = mask != ref
            rmse = float(np.sqrt(np.mean((vis - ref_vis) ** 2)))
            bench = run([a.clraster, "bench", SCENE, "--frames", str(a.frames), "--warmup", "1",
                         "--rebuild-shadow-maps"] + sets_args(sets))
            frame = float(re.search(r"^frames: .*?median ([\d.]+) ms/frame", bench, re.M).group(1))
            shadow = sum(float(m.group(1)) for m in re.finditer(r"^  (?=\S)[^\n]*shadow[^\n]*?median\s+([\d.]+) ms", bench, re.M))
            n, nn = int(wrong.sum()), int((wrong & near).sum())
            print(f"{name:<18} {frame:9.2f} {shadow:10.2f} {n:9,} {nn:10,} {n - nn:10,} {n / max(1, edge.sum()):11.3f} "
                  f"{rmse:9.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
