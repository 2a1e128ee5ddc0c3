#!/usr/bin/env python3
"""Roofline table: each stage of `clraster bench` on each bench scene beside
this machine's limit for the work it does, all measured in the same run.

    python3 bench/roofline.py [--frames 10] [--warmup 3] [--scenes a,b,...] [--reps 7]
                              [--out table.md] [--json out.json] [--doc docs/performance.md]
                              [--build DIR] [--no-build]

Runs, in order:
  clraster_limits --json       bandwidth, Phong, atomics, raster tests, launch cost (kernels/probe/limits.cl)
  for each scene:
    clraster_limits --counts   vertices and triangles the vertex/setup stages run over
    clraster render --stats    one frame's counters: triangles rasterised, bin entries, fragments tested,
                               transparent fragments stored
    clraster bench --frames N --warmup W --rebuild-shadow-maps   per-stage median device ms
                               (every map every frame, so the shadow-map stages show)
  clraster_limits --json       again; each limit is the better of the two medians (a limit is what the
                               machine can do; the run with less interference shows it)

Per stage: work W (unit), achieved rate W / t, the limit rate, model ms = the
time the work takes at the limit (max of the compute and memory terms, plus
the queued-launch cost), factor = t / model ms; "within 3x" when factor <= 3,
else a one-line reason from the counts. Models (bytes per item are the
renderer's buffers, kernels/clr_shared.h):
  vertex   V vertices, 72 B each (position + normal in, 3 records of 16 B out) / bandwidth
  setup    T triangles: 16 B index record + a 16 B clip record per vertex + 96 B per raster triangle out
  bin      2 atomic increments per (triangle, tile) entry (count + scatter) at the atomic_add rate,
           raster triangles read twice (96 B) + 4 B per entry
  raster   covered samples ("fragments tested") per second beside the raster micro-kernel's tests/s;
           model = every bin entry's 16x16 tile tested at that rate, or the 8 B/sample key store
  shade    samples at the Phong micro-kernel rate for L lights (fit fixed + L * per_light),
           or 8 B key in + 12 B colour out per sample
  output   12 B in + 3 B out per pixel / bandwidth
  shadow map: light N   per face: V*28 B + T*112 B + 4 B per texel / bandwidth (no counters per face)
  vertex_light / face_light   2 sides x (vertices | triangles) at the Phong rate
  transparency insert   stored fragments: Phong per fragment + 2 atomics + 32 B node
  transparency resolve  4 B head + 32 B per node + 24 B per sample / bandwidth
Stages without a model (clear, transparency setup) are listed with their time.
The micro-kernels are ideal cases (procedural inputs, no gathers, exponent by
squaring): "within 3x" is a strong result, not a given.
"""
import argparse
import json
import os
import re
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import perf_common as pc  # noqa: E402


def run_limits(exe, reps):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "limits.json")
        text = pc.run([exe, "--reps", str(reps), "--json", path], timeout=900)
        with open(path) as f:
            data = json.load(f)
    data["text"] = text
    return data


def merge_limits(a, b):
    """Best of two runs per limit (highest rate; lowest cost for the 'cost' entries)."""
    out = {}
    lower_is_better = {"launch", "phong_ns_fixed", "phong_ns_per_light"}
    for k, va in a["limits"].items():
        vb = b["limits"].get(k, va)
        pick = min(va, vb, key=lambda v: v["value"]) if k in lower_is_better else max(va, vb, key=lambda v: v["value"])
        out[k] = dict(pick, runs=[va["value"], vb["value"]])
    return out


def counts(limits_exe, scene):
    text = pc.run([limits_exe, "--counts", scene])
    m = re.search(r"counts vertices (\d+) stride (\d+) triangles (\d+) objects (\d+)", text)
    return {"vertices": int(m.group(1)), "triangles": int(m.group(3)), "objects": int(m.group(4))}


def scene_facts(path):
    with open(path) as f:
        s = json.load(f)
    lights = [l for l in s.get("lights", []) if l.get("type") != "ambient"]
    shadowed = [l for l in lights if isinstance(l.get("shadow"), dict)]
    maps = {}  # scene light index (as in the stage name "shadow map: light N") -> (faces, texels)
    for i, l in enumerate(s.get("lights", [])):
        sh = l.get("shadow")
        if not isinstance(sh, dict) or sh.get("method", "map") != "map":
            continue
        res = int(sh.get("resolution", 1024))
        n = 6 if l["type"] == "point" or (l["type"] == "spot" and float(l.get("cutoff", 45)) > 60) else 1
        maps[i] = (n, n * res * res)
    render = s.get("render", {})
    return {"lights": len(lights), "spots": sum(l["type"] == "spot" for l in lights), "shadowed": len(shadowed),
            "pcf": [int(l["shadow"].get("pcf", 1)) for l in shadowed], "maps": maps,
            "samples": int(render.get("samples", 1)), "width": s["image"]["width"], "height": s["image"]["height"],
            "shading": sorted({o.get("shading", "phong") for o in s.get("objects", [])})}


def fmt_rate(v):
    for div, suf in ((1e9, "G"), (1e6, "M"), (1e3, "k")):
        if abs(v) >= div:
            return f"{v / div:.3g} {suf}"
    return f"{v:.3g} "


def stage_rows(name, facts, cnt, st, bench, L):
    """One row per stage: dict(stage, ms, work, unit, achieved, limit, limit_src, model_ms, reason)."""
    bw = L["bandwidth"]["value"] * 1e9  # B/s
    launch_s = L["launch"]["value"] * 1e-6
    atom = L["atomic_add32"]["value"] * 1e6
    r32 = L["raster32"]["value"] * 1e9
    ns_fixed, ns_light = L["phong_ns_fixed"]["value"], L["phong_ns_per_light"]["value"]
    nl = max(facts["lights"], 1)
    phong_rate = 1e9 / max(ns_fixed + ns_light * nl, 1e-3)  # samples/s for the scene's light count
    V, T = cnt["vertices"], cnt["triangles"]
    S = facts["width"] * facts["height"] * facts["samples"]
    P = facts["width"] * facts["height"]
    R = st.get("rasterised", 0)
    E = st.get("bin_entries", 0)
    F = st.get("fragments", 0)
    launches = st.get("launches", {})
    rows = []

    def add(stage, work, unit, achieved_unit, limit_rate, limit_src, model_s, reason_fn):
        if stage not in bench["stages"]:
            return
        ms = bench["stages"][stage]
        t = ms / 1e3
        model_s += launches.get(stage, 1) * launch_s
        factor = t / model_s if model_s > 0 else float("nan")
        achieved = work / t if t > 0 else float("nan")
        row = {"stage": stage, "ms": ms, "work": work, "unit": unit, "achieved": achieved,
               "achieved_unit": achieved_unit, "limit": limit_rate, "limit_src": limit_src,
               "model_ms": model_s * 1e3, "factor": factor}
        row["reason"] = "" if factor <= 3 else reason_fn(row)
        rows.append(row)

    # vertex
    vb = 72.0
    add("vertex", V, "vertices", "vertices/s", bw / vb, f"bandwidth / {vb:.0f} B", V * vb / bw,
        lambda r: (f"{r['ms']:.2f} ms for {V:,} vertices: {1e6 * r['ms'] / 1e3 / max(V, 1):.1f} ns each; "
                   "compute-bound transform (3x4 matrices, normal matrix, 16 per work-item), not memory"))
    # setup
    sb = T * 16 + V * 16 + R * 96
    add("setup", T, "triangles", "triangles/s", bw * T / max(sb, 1), f"bandwidth / {sb / max(T, 1):.0f} B per triangle",
        sb / bw, lambda r: (f"{1e9 * r['ms'] / 1e3 / max(T, 1):.1f} ns per triangle: cull, clip, snap and edge "
                            "setup are compute (64-bit edge constants), plus gathers of 3 vertex records"))
    # bin
    bin_mem = 2 * R * 96 + E * 4
    bin_atom = 2 * E / atom
    bin_model = max(bin_mem / bw, bin_atom)
    add("bin", E, "(tri, tile) entries", "entries/s", E / bin_model if bin_model else float("nan"),
        "2 atomic_add per entry / bandwidth", bin_model,
        lambda r: (f"{R:,} raster triangles, {E:,} entries ({E / max(R, 1):.2f} per triangle): the count and "
                   "scatter walks are per-triangle loops (bbox, exact tile-overlap edge tests), the atomics hit "
                   "shared tile counters (contended: pocl-notes 63-107 Mops/s vs own-address), "
                   "bin_offsets is one serial work-item over all tiles"))
    # raster
    tests = E * 256
    r_model = max(tests / r32, S * 8 / bw)
    add("raster", F, "covered samples", "fragments/s", r32, "raster32 micro-kernel tests/s", r_model,
        lambda r: (f"{F:,} covered of {tests:,} tile sample tests ({100 * F / max(tests, 1):.1f}% useful, "
                   f"{F / max(R, 1):.1f} samples per raster triangle): small triangles waste most of a 16x16 "
                   f"tile; all tile tests at the micro-kernel rate would take {1e3 * tests / r32:.1f} ms"))
    # shade
    spp_bytes = 20
    sh_model = max(S / phong_rate, S * spp_bytes / bw)
    extra = []
    if facts["shadowed"]:
        extra.append(f"{facts['shadowed']} shadowed light(s), PCF {'/'.join(str(p) for p in facts['pcf'])}: "
                     f"{sum(p * p for p in facts['pcf'])} map lookups per sample not in the micro-kernel")
    if facts["spots"]:
        extra.append(f"{facts['spots']} spot cone(s) with a real exponent (exp2/log2)")
    add("shade", S, "samples", "samples/s", phong_rate, f"Phong micro-kernel, {nl} light(s)", sh_model,
        lambda r: "; ".join(extra + ["attributes re-gathered per sample from the triangle id (3 vertex records, "
                                     "random reads), real-valued ns via exp2/log2 vs squaring in the micro-kernel"]))
    # output
    ob = P * 15
    add("output", P, "pixels", "pixels/s", bw / 15, "bandwidth / 15 B", ob / bw,
        lambda r: (f"{ob / (r['ms'] / 1e3) / 1e9:.2f} GB/s: measured in one frame only (bench reads back only "
                   "the last frame, so this is the kernel's single launch, buffer first touched there); "
                   "RGB8 bytes stored one at a time"))
    # shadow maps: one stage per light, faces each
    for stage in bench["stages"]:
        if not stage.startswith("shadow map"):
            continue
        m = re.search(r"light (\d+)", stage)
        faces, texels = facts["maps"].get(int(m.group(1)) if m else -1, (1, 2048 * 2048))
        mb = faces * (V * 28 + T * 112) + texels * 4
        add(stage, T * faces, "triangle-faces", "triangles/s", bw * T * faces / max(mb, 1),
            "bandwidth (depth-only vertex + setup + map)", mb / bw,
            lambda r, faces=faces, parts=bench.get("parts", {}).get(stage, {}): (
                f"{faces:.0f} face(s): each runs the whole depth-only pipeline over all {T:,} triangles"
                + (" (" + ", ".join(f"{k} {v:.1f} ms" for k, v in parts.items() if v >= 0.05) + ")" if parts
                   else " (vertex, setup, bin, raster)")
                + "; raster and setup are compute-bound like the camera view's (tile tests of a "
                f"{(texels / max(faces, 1)) ** 0.5:.0f}^2 face), not bandwidth-bound"))
    # gouraud / flat lighting
    add("vertex_light", 2 * V, "vertex sides", "lit vertices/s", phong_rate, f"Phong micro-kernel, {nl} light(s)",
        2 * V / phong_rate, lambda r: "per-vertex colour sets for both sides; gathers of material per vertex")
    add("face_light", 2 * T, "face sides", "lit faces/s", phong_rate, f"Phong micro-kernel, {nl} light(s)",
        2 * T / phong_rate, lambda r: "per-face colour sets for both sides; centroid from 3 gathered vertices")
    # transparency
    N = st.get("oit_stored", 0)
    if N:
        ins_model = max(N / phong_rate + 2 * N / atom, N * 32 / bw)
        add("transparency insert", N, "stored fragments", "fragments/s", N / ins_model,
            "Phong + 2 atomics + 32 B per fragment", ins_model,
            lambda r: (f"{N:,} fragments shaded and linked: the transparent view is rasterised again "
                       "(tile tests as in raster), each fragment shaded and two atomics (node, head swap)"))
        res_mem = S * 4 + N * 32 + S * 24
        add("transparency resolve", S, "samples", "samples/s", S * bw / res_mem, "bandwidth: heads + nodes + colour",
            res_mem / bw, lambda r: f"per-sample list walk (dependent loads) and a {N / max(S, 1):.2f}-deep average sort")
    for stage, ms in bench["stages"].items():
        if not any(r["stage"] == stage for r in rows):
            rows.append({"stage": stage, "ms": ms, "work": None, "unit": "", "achieved": None, "achieved_unit": "",
                         "limit": None, "limit_src": "no model", "model_ms": None, "factor": None, "reason": ""})
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--frames", type=int, default=10)
    ap.add_argument("--warmup", type=int, default=3)
    ap.add_argument("--reps", type=int, default=7, help="repetitions of each micro-kernel per limits run")
    ap.add_argument("--scenes", default=",".join(pc.SCENE_ORDER))
    ap.add_argument("--out", help="write the tables as markdown here")
    ap.add_argument("--json", help="write everything here")
    ap.add_argument("--doc", help="markdown file whose perf:limits and perf:roofline blocks are replaced")
    ap.add_argument("--build", default=pc.DEFAULT_BUILD, help="build dir with clraster and clraster_limits")
    ap.add_argument("--no-build", action="store_true")
    a = ap.parse_args()
    t0 = time.time()
    bdir = pc.ensure_clraster(a.build, targets=("clraster", "clraster_limits"), no_build=a.no_build)
    clraster, limits_exe = os.path.join(bdir, "clraster"), os.path.join(bdir, "clraster_limits")
    info = pc.machine_info(clraster)

    pc.log("roofline: limits (1 of 2)")
    l1 = run_limits(limits_exe, a.reps)
    per_scene = {}
    for s in a.scenes.split(","):
        s = s.strip()
        if not s:
            continue
        path = s if s.endswith(".json") else pc.bench_scene(s)
        name = os.path.splitext(os.path.basename(path))[0]
        pc.log(f"roofline: {name}")
        facts = scene_facts(path)
        cnt = counts(limits_exe, path)
        st = pc.clraster_stats(clraster, path)
        bench = pc.clraster_bench(clraster, path, a.frames, a.warmup, extra=["--rebuild-shadow-maps"])
        per_scene[name] = {"facts": facts, "counts": cnt, "stats": st, "bench": bench}
    pc.log("roofline: limits (2 of 2)")
    l2 = run_limits(limits_exe, a.reps)
    L = merge_limits(l1, l2)
    for name, d in per_scene.items():
        d["rows"] = stage_rows(name, d["facts"], d["counts"], d["stats"], d["bench"], L)
    seconds = time.time() - t0

    head = (f"Measured {pc.machine_line(info)}; `clraster bench --frames {a.frames} --warmup "
            f"{a.warmup} --rebuild-shadow-maps` per-stage median device ms, counts from `clraster render --stats`, "
            f"limits from two `clraster_limits --reps {a.reps}` runs (before and after; the better median of each). "
            f"Host calibration ratios (2-thread / 1-thread time; 1.0 = two free cores): "
            f"{', '.join(f'{c:.2f}' for c in l1['calib'] + l2['calib'])}. Script time {seconds / 60:.1f} min.")
    lim_table = ["| limit | value | unit | run 1, run 2 | what |", "|---|---:|---|---|---|"]
    for k, v in L.items():
        lim_table.append(f"| {k} | {v['value']:.3f} | {v['unit']} | {v['runs'][0]:.3f}, {v['runs'][1]:.3f} | {v['note']} |")
    roof = [head, "",
            "| scene | stage | ms | work | achieved | limit | limit from | ms at limit | factor | verdict | reason (over 3x) |",
            "|---|---|---:|---|---:|---:|---|---:|---:|---|---|"]
    summary = ["| scene | frame ms (rebuild) | sum of stage ms (no output) | sum at the limits | frame / limits | stages over 3x |",
               "|---|---:|---:|---:|---:|---|"]
    for name, d in per_scene.items():
        tot, tot_model, over = 0.0, 0.0, []
        for r in d["rows"]:
            if r["stage"] != "output":  # output runs in the last (read-back) frame only
                tot += r["ms"]
            if r["factor"] is None:
                roof.append(f"| {name} | {r['stage']} | {r['ms']:.3f} | | | | no model | | | | |")
                continue
            if r["stage"] != "output":
                tot_model += r["model_ms"]
            verdict = "within 3x" if r["factor"] <= 3 else "**over 3x**"
            if r["factor"] > 3:
                over.append(f"{r['stage']} ({r['factor']:.1f}x)")
            roof.append(f"| {name} | {r['stage']} | {r['ms']:.3f} | {r['work']:,.0f} {r['unit']} | "
                        f"{fmt_rate(r['achieved'])}{r['achieved_unit']} | {fmt_rate(r['limit'])}{r['achieved_unit']} | "
                        f"{r['limit_src']} | {r['model_ms']:.3f} | {r['factor']:.1f} | {verdict} | {r['reason']} |")
        summary.append(f"| {name} | {d['bench']['wall_ms']:.2f} | {tot:.2f} | {tot_model:.2f} | "
                       f"{d['bench']['wall_ms'] / max(tot_model, 1e-9):.1f} | {', '.join(over) or '-'} |")
    print("\n".join(lim_table))
    print()
    print("\n".join(roof))
    print()
    print("\n".join(summary))
    if a.out:
        with pc.atomic_open(a.out) as f:
            f.write("<!-- generated by bench/roofline.py -->\n\n" + "\n".join(lim_table) + "\n\n" + "\n".join(roof)
                    + "\n\n" + "\n".join(summary) + "\n")
    if a.json:
        with pc.atomic_open(a.json) as f:
            json.dump({"machine": info, "limits": L, "limit_runs": [l1, l2], "scenes": per_scene,
                       "seconds": seconds}, f, indent=1, default=str)
    pc.fill_doc(a.doc, {"limits": lim_table, "roofline": roof, "roofline-summary": summary})
    return 0


if __name__ == "__main__":
    sys.exit(main())
