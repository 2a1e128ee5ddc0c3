#!/usr/bin/env python3
"""Quality-vs-time study: what each accuracy knob of the rasterizer costs in
milliseconds and memory, and how far each setting is from the exact reference.

    python3 bench/quality_study.py [--clraster build/clraster] [--quick] [--out DIR]

Drives the clraster CLI only (nothing is imported from the build):
  clraster reference SCENE -o ref.exr --samples S [--texture-samples T] --set ...  ground truth, once per reference
  clraster bench SCENE --frames N --warmup 2 --set ...       median ms/frame (static lights: shadow maps reused)
  clraster render SCENE -o row.exr --stats --set ...         the image, shadow-map build time, transparency pool
  clraster plan SCENE --set ...                               the planned buffers (memory)
  clraster compare REF row.exr                                RMSE, PSNR, max abs, SSIM, FLIP (flip-evaluator)

Scenes are bench/study/{bunny,glass,lowpoly,checker,spot}.json; each sweep
changes one knob over a base configuration and compares against the reference
that isolates that knob (see study() and docs/accuracy.md). A --scenes run
replaces those scenes' rows in an existing study.csv and keeps the others. Writes, under --out
(default docs/accuracy, or build/quality-study-quick/out with --quick):
  study.csv         one row per (scene, sweep, setting)
  references.csv    the ground-truth images: what they are and how long the ray caster took
  study.md          the tables, one per scene and sweep, markdown
  meta.json         wall time of the whole study, machine, mode
Images go to --work (default build/quality-study[-quick]/). Needs python3
alone (the standard library); plotting is bench/plot_study.py (numpy +
matplotlib), kept apart so the study itself never needs them.
"""
import argparse
import concurrent.futures
import csv
import datetime
import hashlib
import json
import os
import platform
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import perf_common  # noqa: E402  (fill_doc, shared with the performance scripts)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# ---------------------------------------------------------------------------
# The study definition.
#
# A reference is (overrides applied to the scene, samples per pixel); the
# reference renderer follows the scene's shading model and
# perspective_correct, and gives exact visibility for every shadowed light
# and every transparent layer whatever the method, so "ideal" references set
# per-pixel Phong and perspective-correct explicitly where the file does not.

FRAME_BUDGET_MS = 12000  # timed frames per setting, all rounds together: at most --frames a round, at least 3
FINE = 512      # segments of the "ideal" lowpoly primitives (quick: 256)
TESS = [8, 16, 32, 64, 128]


def tess(s):
    """Overrides that tessellate all three lowpoly primitives with s segments."""
    r = max(s // 2, 3)
    return [f"objects[0].segments={s}", f"objects[0].rings={max(r, 2)}",
            f"objects[1].segments={s}", f"objects[1].rings={r}",
            f"objects[2].segments={s}"]


def shading(objs, model):
    return [f"objects[{i}].shading={model}" for i in objs]


def shadows(method, res=None, pcf=None, lights=(1, 3)):
    out = []
    for l in lights:
        out.append(f"lights[{l}].shadow.method={method}")
        if res is not None:
            out.append(f"lights[{l}].shadow.resolution={res}")
        if pcf is not None:
            out.append(f"lights[{l}].shadow.pcf={pcf}")
    return out


def study(quick):
    fine = 256 if quick else FINE
    hi_spp = 16 if quick else 64
    volume = shadows("volume")
    unshadowed = shadows("none")  # both rasterizer and reference: the knob alone differs
    lowpoly_phong = shading([0, 1, 2], "phong")
    res_list = [512, 2048, 8192] if quick else [512, 1024, 2048, 4096, 8192]
    pcf_list = [1, 5] if quick else [1, 3, 5, 7]
    tess_list = [8, 32] if quick else TESS
    k_list = [1, 4, 16] if quick else [1, 2, 4, 8, 16, 32]
    presets = [(p, [], p) for p in ("draft", "balanced", "exact")]

    def spp_rows(base):
        return [(f"samples {s}", base + [f"render.samples={s}"], None) for s in (1, 4, 16)]

    def persp_rows(base):
        return [("perspective-correct", base + ["render.perspective_correct=true"], None),
                ("screen-linear", base + ["render.perspective_correct=false"], None)]

    scenes = {}
    scenes["bunny"] = {
        "file": "bench/study/bunny.json",
        "sweeps": [
            {"name": "shadows", "knob": "shadow method on both shadowed lights (point: cube map, spot: one face)",
             "ref": ([], 1),
             "rows": [("planar", shadows("planar"), None)]
             + [(f"map {r} pcf {p}", shadows("map", r, p), None) for r in res_list for p in pcf_list]
             + [("volume", volume, None)]},
            {"name": "shading", "knob": "shading model of the bunny (69k triangles), shadows off in both",
             "ref": (unshadowed, 1),
             "rows": [(m, unshadowed + shading([0], m), None) for m in ("flat", "gouraud", "phong")]},
            {"name": "interpolation", "knob": "perspective-correct vs screen-linear, shadows off in both",
             "ref": (unshadowed, 1), "rows": persp_rows(unshadowed)},
            {"name": "samples", "knob": f"supersampling, volume shadows (reference {hi_spp} spp)",
             "ref": ([], hi_spp), "rows": spp_rows(volume)},
            {"name": "presets", "knob": "--quality presets (reference 16 spp, exact shadows)",
             "ref": ([], 16), "rows": presets},
        ]}
    scenes["glass"] = {
        "file": "bench/study/glass.json",
        "sweeps": [
            {"name": "transparency", "knob": "transparency method (reference: every layer blended exactly)",
             "ref": ([], 1),
             "rows": [(f"linked-list K={k}", ["render.transparency.method=linked-list",
                                              f"render.transparency.max_layers={k}"], None) for k in k_list]
             + [("sorted", ["render.transparency.method=sorted"], None),
                ("weighted", ["render.transparency.method=weighted"], None)]},
            {"name": "interpolation", "knob": "perspective-correct vs screen-linear",
             "ref": ([], 1), "rows": persp_rows(["render.transparency.max_layers=32"])},
            {"name": "samples", "knob": f"supersampling, linked-list K=32 (reference {hi_spp} spp)",
             "ref": ([], hi_spp), "rows": spp_rows(["render.transparency.max_layers=32"])},
            {"name": "presets", "knob": "--quality presets (reference 16 spp, all layers)",
             "ref": ([], 16), "rows": presets},
        ]}
    scenes["lowpoly"] = {
        "file": "bench/study/lowpoly.json",
        "sweeps": [
            {"name": "tessellation", "knob": f"segments x shading model (reference: the ideal surface, "
                                             f"{fine} segments, per-pixel Phong)",
             "ref": (tess(fine) + lowpoly_phong, 1),
             "rows": [(f"{m} {s} seg", tess(s) + shading([0, 1, 2], m), None)
                      for s in tess_list for m in ("flat", "gouraud", "phong")]},
            {"name": "interpolation", "knob": "perspective-correct vs screen-linear (Gouraud objects, "
                                              "Phong floor of two triangles)",
             "ref": ([], 1), "rows": persp_rows([])},
            {"name": "samples", "knob": f"supersampling (Gouraud, 16 segments; reference {hi_spp} spp)",
             "ref": ([], hi_spp), "rows": spp_rows([])},
            {"name": "presets", "knob": "--quality presets (reference 16 spp, per-pixel Phong, same 16 segments)",
             "ref": (lowpoly_phong, 16), "rows": presets},
        ]}
    tex_samples = 64 if quick else 256
    filters = [(f, [f"render.texture_filter={f}"], None) for f in ("nearest", "bilinear", "trilinear")] + [
        (f"anisotropic {n}", ["render.texture_filter=anisotropic", f"render.anisotropy={n}"], None)
        for n in (2, 4, 8, 16)]
    for name, file, what in (("checker", "bench/study/checker.json", "checkerboard floor at a grazing angle"),
                             ("spot", "bench/study/spot.json", "the spot cow, 2048^2 checkerboard map_kd")):
        scenes[name] = {
            "file": file,
            "sweeps": [
                {"name": "filter", "knob": f"texture filter, {what} (reference: {tex_samples} bilinear level-0 "
                                           f"lookups over each pixel's footprint, geometry at the pixel centre)",
                 "ref": ([], 1), "ref_flags": ["--texture-samples", str(tex_samples)], "texture": True,
                 "rows": filters},
                {"name": "presets", "knob": "--quality presets (reference 16 spp, 16 lookups per sample)",
                 "ref": ([], 16), "ref_flags": ["--texture-samples", "16"], "texture": True, "rows": presets},
            ]}
    return scenes


# ---------------------------------------------------------------------------
# Running the CLI.

def run(cmd, log):
    t = time.monotonic()
    p = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    log.write("$ " + " ".join(cmd) + f"   # {time.monotonic() - t:.1f} s\n" + p.stdout + p.stderr)
    log.flush()
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({p.returncode}):\n{p.stdout}{p.stderr}")
    return p.stdout


def sets(overrides):
    out = []
    for o in overrides:
        out += ["--set", o]
    return out


def key(*parts):
    return hashlib.sha1(json.dumps(parts).encode()).hexdigest()[:12]


def parse_bench(text):
    m = re.search(r"median ([0-9.]+) ms/frame wall \(min ([0-9.]+), max [0-9.]+\), device ([0-9.]+) ms", text)
    if not m:
        raise RuntimeError("cannot read bench output:\n" + text)
    return float(m.group(1)), float(m.group(2)), float(m.group(3))


def parse_stats(text):
    """Shadow-map build (device ms), wall ms of the (first) frame, transparency pool (MiB)."""
    map_ms = sum((float(x) for x in re.findall(r"^\s+shadow map[^:]*: light \d+: ([0-9.]+) ms", text, re.M)), 0.0)
    frame = re.search(r"^frame: [0-9.]+ ms device, ([0-9.]+) ms wall", text, re.M)
    pool = re.search(r"pool (\d+) MiB", text)
    return map_ms, float(frame.group(1)) if frame else 0.0, float(pool.group(1)) if pool else 0.0


def parse_plan_mib(text):
    """Sum of the planned buffers in MiB, the planned transparency node pool and the texture pyramids."""
    total = nodes = tex = 0.0
    device = text.split("buffers:", 1)[-1].split("kernel programs:", 1)[0]  # not the host copies
    for name, kib in re.findall(r"^  (.+?)  (\d+) KiB", device, re.M):
        total += int(kib) / 1024.0
        if name.startswith("oit_nodes"):
            nodes += int(kib) / 1024.0
        if name.startswith("tex_texels"):
            tex += int(kib) / 1024.0
    return total, nodes, tex


def parse_compare(text):
    def num(label):
        m = re.search(rf"^{label}: ([-+0-9.eEinf]+)", text, re.M)
        return float(m.group(1)) if m else float("nan")
    return {"rmse": num("RMSE"), "psnr": num("PSNR"), "max_abs": num("max abs"), "ssim": num("SSIM"),
            "flip": num("FLIP"),
            "over": float(re.search(r"^over threshold: ([0-9.]+)%", text, re.M).group(1))}


# ---------------------------------------------------------------------------

def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--clraster", default=os.environ.get("CLRASTER", os.path.join(ROOT, "build", "clraster")))
    ap.add_argument("--quick", action="store_true", help="smoke run: 320x180, fewer settings, 2 frames")
    ap.add_argument("--out", help="tables (default docs/accuracy; --quick: <work>/out)")
    ap.add_argument("--work", help="images and logs (default build/quality-study[-quick])")
    ap.add_argument("--frames", type=int, help="timed frames per setting and round (default 7; --quick 2)")
    ap.add_argument("--rounds", type=int, help="interleaved timing rounds: every setting is timed once a round and "
                                               "ms/frame is the median of its rounds' medians (default 3; --quick 1)")
    ap.add_argument("--scenes", help="comma-separated subset of bunny,glass,lowpoly,checker,spot")
    ap.add_argument("--jobs", type=int, default=2, help="image comparisons run at a time (after all timings)")
    ap.add_argument("--doc", help="markdown file whose <!-- BEGIN study:... --> blocks get the tables "
                                  "(default docs/accuracy.md, none with --quick)")
    ap.add_argument("--tables-only", action="store_true",
                    help="render nothing: rewrite study.md and the --doc blocks from --out's study.csv")
    a = ap.parse_args()
    doc = a.doc or (None if a.quick else os.path.join(ROOT, "docs", "accuracy.md"))
    if a.tables_only:
        out = os.path.abspath(a.out or os.path.join(ROOT, "docs", "accuracy"))
        rows, ref_rows, meta = read_outputs(out)
        write_markdown(out, study(meta["mode"] == "quick"), rows, ref_rows, meta, doc)
        return
    if not os.access(a.clraster, os.X_OK):
        sys.exit(f"quality_study: no clraster binary at {a.clraster} (build it, or pass --clraster)")
    work = os.path.abspath(a.work or os.path.join(ROOT, "build", "quality-study-quick" if a.quick else "quality-study"))
    out = os.path.abspath(a.out or (os.path.join(work, "out") if a.quick else os.path.join(ROOT, "docs", "accuracy")))
    os.makedirs(work, exist_ok=True)
    os.makedirs(out, exist_ok=True)
    frames = a.frames or (2 if a.quick else 7)
    rounds = max(1, a.rounds or (1 if a.quick else 3))
    warmup = 1 if a.quick else 2
    size = ["image.width=320", "image.height=180"] if a.quick else []
    clr = os.path.abspath(a.clraster)
    scenes = study(a.quick)
    if a.scenes:
        scenes = {k: v for k, v in scenes.items() if k in a.scenes.split(",")}
    log = open(os.path.join(work, "study.log"), "w")
    t_start = time.monotonic()
    calibration = [perf_common.calibration_ratio()]

    # 1. Ground truth, once per distinct (scene, overrides, spp).
    refs = {}
    ref_rows = []
    for sname, sc in scenes.items():
        for sw in sc["sweeps"]:
            ov, spp = sw["ref"]
            flags = sw.get("ref_flags", [])
            k = key(sname, ov, spp, size, *flags)
            sw["ref_key"] = k
            if k in refs:
                continue
            path = os.path.join(work, f"ref-{sname}-{k}.exr")
            txt = run([clr, "reference", sc["file"], "-o", path, "--samples", str(spp)] + flags + sets(size + ov), log)
            secs = re.search(r", ([0-9.]+) s\)", txt)
            tris = re.search(r", (\d+) triangles", txt)
            refs[k] = path
            ref_rows.append({"scene": sname, "reference": k, "samples": spp, "overrides": " ".join(flags + ov),
                             "triangles": tris.group(1) if tris else "", "seconds": secs.group(1) if secs else ""})
            print(f"reference {sname} {spp} spp {' '.join(ov)}: {secs.group(1) if secs else '?'} s", flush=True)

    # 2. Timings, images and memory, one setting at a time (the machine is
    #    otherwise idle: comparisons wait until every timing is done).
    measured = {}
    rows = []
    for sname, sc in scenes.items():
        for sw in sc["sweeps"]:
            for label, ov, preset in sw["rows"]:
                q = ["--quality", preset] if preset else []
                k = key(sname, ov, preset, size)
                if k not in measured:
                    img = os.path.join(work, f"{sname}-{k}.exr")
                    stats = run([clr, "render", sc["file"], "-o", img, "--stats"] + q + sets(size + ov), log)
                    map_ms, first_ms, pool = parse_stats(stats)
                    # Slow settings get fewer timed frames (at least 3): about FRAME_BUDGET_MS in all rounds.
                    n = max(min(3, frames), min(frames, int(FRAME_BUDGET_MS / rounds / max(first_ms, 1.0))))
                    bench_cmd = [clr, "bench", sc["file"], "--frames", str(n), "--warmup", str(warmup)] + q + sets(
                        size + ov)
                    ms, ms_min, dev_ms = parse_bench(run(bench_cmd, log))
                    plan_mib, nodes_mib, tex_mib = parse_plan_mib(
                        run([clr, "plan", sc["file"]] + q + sets(size + ov), log))
                    mem = plan_mib - nodes_mib + max(nodes_mib, pool)
                    measured[k] = {"ms_frame": ms, "ms_min": ms_min, "device_ms": dev_ms, "map_ms": map_ms,
                                   "memory_mb": mem, "tex_mb": tex_mib, "frames": n, "image": img,
                                   "bench_cmd": bench_cmd, "round_ms": [ms], "round_dev": [dev_ms]}
                    print(f"{sname:8s} {sw['name']:13s} {label:22s} {ms:9.2f} ms/frame  +{map_ms:8.1f} ms maps  "
                          f"{mem:8.1f} MiB", flush=True)
                rows.append({"scene": sname, "sweep": sw["name"], "setting": label, "key": k,
                             "overrides": " ".join(["--quality " + preset] if preset else ov),
                             "reference": sw["ref_key"], "ref_samples": sw["ref"][1], **measured[k]})

    # 2b. Rounds 2..R time every setting again in the same order, so slow and
    #     fast phases of a shared machine fall on every setting alike; a
    #     setting's ms/frame is the median of its rounds' medians.
    for r in range(1, rounds):
        for k, m in measured.items():
            ms, ms_min, dev_ms = parse_bench(run(m["bench_cmd"], log))
            m["round_ms"].append(ms)
            m["round_dev"].append(dev_ms)
            m["ms_min"] = min(m["ms_min"], ms_min)
        print(f"timing round {r + 1} of {rounds} done", flush=True)
    for m in measured.values():
        m["ms_frame"] = perf_common.median(m["round_ms"])
        m["device_ms"] = perf_common.median(m["round_dev"])
        m["ms_rounds"] = " ".join(f"{x:.2f}" for x in m["round_ms"])
    for row in rows:
        row.update({c: measured[row["key"]][c] for c in ("ms_frame", "device_ms", "ms_min", "ms_rounds")})
    calibration.append(perf_common.calibration_ratio())

    # 3. Error metrics (two at a time: FLIP is a python process per pair).
    def compare(row):
        return parse_compare(run([clr, "compare", refs[row["reference"]], row["image"]], log))
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as ex:
        for row, metrics in zip(rows, ex.map(compare, rows)):
            row.update(metrics)

    elapsed = time.monotonic() - t_start
    meta = {
        "mode": "quick" if a.quick else "full", "seconds": round(elapsed, 1),
        "frames": frames, "warmup": warmup, "image": "320x180" if a.quick else "scene size (960x540 or 640x360)",
        "rounds": rounds, "calibration": [round(c, 2) for c in calibration],
        "date": datetime.datetime.now().isoformat(timespec="seconds"),
        "machine": f"{platform.node()} {platform.machine()} {os.cpu_count()} cpus",
        "device": device_line(clr, log),
        "commit": subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True,
                                 text=True).stdout.strip()}
    n = len(rows)
    if a.scenes and os.path.exists(os.path.join(out, "study.csv")):
        rows, ref_rows, meta = merge_outputs(out, list(scenes), rows, ref_rows, meta)
        scenes = study(a.quick)
    write_outputs(out, scenes, rows, ref_rows, meta, doc)
    print(f"study: {n} rows in {elapsed / 60:.1f} min; tables in {out}")


def merge_outputs(out, names, rows, ref_rows, meta):
    """A --scenes run replaces those scenes' rows in an earlier run's outputs and keeps the
    others; its meta becomes an update beside the earlier run's (for the scenes it names)."""
    old_rows, old_refs, old_meta = read_outputs(out)
    order = list(study(meta["mode"] == "quick"))
    rank = {name: i for i, name in enumerate(order)}
    rows = sorted([r for r in old_rows if r["scene"] not in names] + rows, key=lambda r: rank.get(r["scene"], 99))
    ref_rows = [r for r in old_refs if r["scene"] not in names] + ref_rows
    updates = [u for u in old_meta.get("updates", []) if not set(u["scenes"]) <= set(names)]
    old_meta["updates"] = updates + [{**meta, "scenes": names}]
    return rows, ref_rows, old_meta


def device_line(clr, log):
    try:
        return run([clr, "devices"], log).strip().splitlines()[0]
    except Exception:
        return "?"


COLUMNS = ["scene", "sweep", "setting", "ms_frame", "map_ms", "memory_mb", "tex_mb", "rmse", "psnr", "ssim", "flip",
           "max_abs", "over", "ref_samples", "reference", "ms_min", "device_ms", "frames", "overrides", "ms_rounds"]


def fmt(v, nd):
    if isinstance(v, float):
        if v != v:
            return "n/a"
        if v == float("inf"):
            return "inf"
        return f"{v:.{nd}f}" if nd >= 0 else f"{v:.3g}"
    return str(v)


def write_outputs(out, scenes, rows, ref_rows, meta, doc):
    with perf_common.atomic_open(os.path.join(out, "study.csv"), newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({c: (f"{r[c]:.6g}" if isinstance(r.get(c), float) else r.get(c, "")) for c in COLUMNS})
    with perf_common.atomic_open(os.path.join(out, "references.csv"), newline="") as f:
        w = csv.DictWriter(f, fieldnames=["scene", "reference", "samples", "triangles", "seconds", "overrides"])
        w.writeheader()
        w.writerows(ref_rows)
    with perf_common.atomic_open(os.path.join(out, "meta.json")) as f:
        json.dump(meta, f, indent=2)
        f.write("\n")
    write_markdown(out, scenes, rows, ref_rows, meta, doc)


def read_outputs(out):
    """study.csv, references.csv and meta.json of an earlier run (--tables-only)."""
    with open(os.path.join(out, "study.csv")) as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for c in COLUMNS:
            if c not in ("scene", "sweep", "setting", "reference", "overrides", "ms_rounds"):
                try:
                    r[c] = float(r[c])
                except (KeyError, ValueError):
                    pass
    with open(os.path.join(out, "references.csv")) as f:
        ref_rows = list(csv.DictReader(f))
    with open(os.path.join(out, "meta.json")) as f:
        meta = json.load(f)
    return rows, ref_rows, meta


TABLE_HEAD = ["| setting | ms/frame | +maps ms | MiB | RMSE | PSNR dB | SSIM | FLIP | max abs | % px > 1.5/255 |",
              "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
# Texture sweeps (no shadow maps): the texture pyramids' share of the memory instead.
TEXTURE_HEAD = [TABLE_HEAD[0].replace("+maps ms", "texture MiB"), TABLE_HEAD[1]]


def table_row(r, first, texture=False):
    second = fmt(r.get("tex_mb", float("nan")), 1) if texture else fmt(r["map_ms"], 1)
    return (f"| {first} | {fmt(r['ms_frame'], 1)} | {second} | {fmt(r['memory_mb'], 1)} | "
            f"{fmt(r['rmse'], -1)} | {fmt(r['psnr'], 2)} | {fmt(r['ssim'], 5)} | {fmt(r['flip'], -1)} | "
            f"{fmt(r['max_abs'], 3)} | {fmt(r['over'], 3)} |")


def sweep_table(scene_file, sw, rows):
    ov, spp = sw["ref"]
    flags = sw.get("ref_flags", [])
    lines = [f"Reference: `clraster reference {scene_file} --samples {spp}" + "".join(" " + f for f in flags)
             + (" " + " ".join("--set " + o for o in ov) if ov else "") + "`", ""]
    texture = sw.get("texture", False)
    lines += TEXTURE_HEAD if texture else TABLE_HEAD
    lines += [table_row(r, r["setting"], texture) for r in rows]
    return lines


def write_markdown(out, scenes, rows, ref_rows, meta, doc):
    def measured(m, what):
        rounds = m.get("rounds", 1)
        timing = (f"{min(3, m['frames'])} to {m['frames']} timed frames per setting "
                  f"(about {FRAME_BUDGET_MS / 1000:.0f} s in all) after {m['warmup']} warm-up")
        if rounds > 1:
            timing = (f"{rounds} interleaved rounds of {min(3, m['frames'])} to {m['frames']} timed frames per "
                      f"setting after {m['warmup']} warm-up (about {FRAME_BUDGET_MS / 1000:.0f} s per setting in "
                      f"all; ms/frame the median of the rounds' medians)")
        calib = ""
        if m.get("calibration"):
            calib = (" Host calibration ratio (fixed scalar work in two processes / in one; 1.0 = two free "
                     f"cores): {m['calibration'][0]:.2f} before the timings, {m['calibration'][-1]:.2f} after.")
        return (f"{what} {m['date'][:10]} at commit {m['commit']} ({m['mode']} run, "
                f"{m['seconds'] / 60:.1f} min): {timing}; images "
                f"{m['image']}; {m['machine']}; {m['device']}.{calib}")
    meta_line = measured(meta, "Measured")
    for u in meta.get("updates", []):
        meta_line += " " + measured(u, f"Scenes {', '.join(u['scenes'])} measured")
    blocks = {"meta": [meta_line]}
    lines = [f"<!-- generated by bench/quality_study.py; do not edit -->", "", meta_line, "",
             "`ms/frame`: median wall time of `clraster bench` (shadow maps of static lights are reused, so "
             "they cost nothing per frame); `+maps ms`: device time to build the shadow maps, paid in every "
             "frame where a light or a caster moves; `MiB`: the planned buffers (`clraster plan`) with the "
             "transparency pool as grown. Errors against the reference named in each heading; "
             "PSNR on linear float RGB with peak 1; FLIP: HDR-FLIP mean (flip-evaluator) on the EXR images.", ""]
    for sname, sc in scenes.items():
        lines += [f"## {sname} (`{sc['file']}`)", ""]
        for sw in sc["sweeps"]:
            srows = [r for r in rows if r["scene"] == sname and r["sweep"] == sw["name"]]
            if not srows:
                continue
            table = sweep_table(sc["file"], sw, srows)
            blocks[f"{sname}:{sw['name']}"] = table
            lines += [f"### {sname}: {sw['name']} - {sw['knob']}", ""] + table + [""]
    presets = TABLE_HEAD[:]
    presets[0] = presets[0].replace("| setting |", "| scene: preset |")
    for sname in scenes:
        presets += [table_row(r, f"{sname}: {r['setting']}") for r in rows
                    if r["scene"] == sname and r["sweep"] == "presets"]
    blocks["presets"] = presets
    refs = ["| scene | samples | triangles | ray-cast seconds (2 threads) | overrides |", "|---|---:|---:|---:|---|"]
    for r in ref_rows:
        refs.append(f"| {r['scene']} | {r['samples']} | {r['triangles']} | {r['seconds']} | "
                    f"{('`' + r['overrides'] + '`') if r['overrides'] else 'the scene file'} |")
    blocks["references"] = refs
    lines += ["## References", ""] + refs + [""]
    with perf_common.atomic_open(os.path.join(out, "study.md")) as f:
        f.write("\n".join(lines))
    if doc and os.path.exists(doc):
        fill_doc(doc, blocks)


def fill_doc(doc, blocks):
    """Replaces each `<!-- BEGIN study:NAME -->` ... `<!-- END study:NAME -->` block of `doc`."""
    perf_common.fill_doc(doc, blocks, tag="study")


if __name__ == "__main__":
    main()
