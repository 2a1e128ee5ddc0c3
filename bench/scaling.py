#!/usr/bin/env python3
"""Scaling: frame time and peak memory of clraster against the size of each
input, one sweep per size axis, with log-log slopes.

    python3 bench/scaling.py [--sweeps triangles,resolution,lights,layers,shadowmap]
                             [--frames 5] [--warmup 1] [--rounds 1] [--quick]
                             [--plots docs/performance] [--json out.json] [--doc docs/performance.md]
                             [--build DIR] [--no-build]

Sweeps (generated scenes go to build/perf-scaling/scenes/):
  triangles   N instances of ../shared/models/stanford-bunny.obj (69,451 triangles each, scale 10) on a
              square grid, camera framing the grid, 1920x1080, bunny-phong's lights and materials; the
              10k and 35k points are the bunny decimated by vertex clustering (the only way below one
              instance); N = 1 .. 144 instances = 69k .. 10M triangles
  resolution  bunny-phong at 1280x720 .. 7680x4320 (--set image.width/height)
  lights      the bunny on its floor with 1 .. 64 point lights on a ring (ambient kept), 1920x1080
  layers      1 .. 64 full-screen transparent quads (alpha 0.2, cull none), linked-list with
              max_layers 64, 1280x720 (64 layers at 1080p would need 4.2 GB of nodes, over the
              renderer's 2 GiB pool cap)
  shadowmap   bunny-shadow with both maps at 512 .. 8192 texels, --rebuild-shadow-maps (7 faces)

Per point: `clraster bench --frames F --warmup W` (median wall ms per frame and per-stage medians;
the median over --rounds interleaved rounds), the process's peak resident memory (getrusage of the
child: on the PoCL CPU device, device buffers are host memory, so this is the peak device + host
memory of the run, scene loading included), and the sum of the buffers `clraster plan` lists (the
plan's estimate; it leaves out the scene's geometry arrays and the bins).
Slopes: least-squares fit of log(ms) on log(size) over all points and over the upper half (where
fixed costs matter least). Plots (matplotlib, optional: skipped with a message when it is missing)
go to --plots as scaling-<sweep>.png: total ms and the main stages against size, log-log.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import perf_common as pc  # noqa: E402

WORK = os.path.join(pc.ROOT, "build", "perf-scaling")
SCENES = os.path.join(WORK, "scenes")
BUNNY = os.path.join(pc.SHARED, "models", "stanford-bunny.obj")
FLOOR = os.path.join(pc.BENCH_SCENES, "meshes", "floor.obj")
BUNNY_TRIS = 69451


# ---- scene generation ------------------------------------------------------------

def base_scene(width=1920, height=1080):
    with open(pc.bench_scene("bunny-phong")) as f:
        s = json.load(f)
    s["image"]["width"], s["image"]["height"] = width, height
    s.pop("x_comment", None)
    return s


def write_scene(name, scene):
    os.makedirs(SCENES, exist_ok=True)
    path = os.path.join(SCENES, name + ".json")
    with pc.atomic_open(path) as f:
        json.dump(scene, f, indent=1)
    return path


def read_obj(path):
    vs, fs = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("v "):
                vs.append(tuple(float(x) for x in line.split()[1:4]))
            elif line.startswith("f "):
                idx = [int(t.split("/")[0]) for t in line.split()[1:]]
                idx = [i - 1 if i > 0 else len(vs) + i for i in idx]
                for k in range(1, len(idx) - 1):
                    fs.append((idx[0], idx[k], idx[k + 1]))
    return vs, fs


def decimate(path, cell, out):
    """Vertex clustering: vertices snapped to a grid of `cell`, each cluster
    replaced by its mean, triangles that collapse dropped. Returns the triangle count."""
    vs, fs = read_obj(path)
    cluster, sums = {}, []
    remap = []
    for v in vs:
        key = tuple(int(math.floor(c / cell)) for c in v)
        if key not in cluster:
            cluster[key] = len(sums)
            sums.append([0.0, 0.0, 0.0, 0])
        i = cluster[key]
        s = sums[i]
        s[0] += v[0]; s[1] += v[1]; s[2] += v[2]; s[3] += 1
        remap.append(i)
    tris = set()
    faces = []
    for a, b, c in fs:
        a, b, c = remap[a], remap[b], remap[c]
        if a == b or b == c or a == c:
            continue
        key = tuple(sorted((a, b, c)))
        if key in tris:
            continue
        tris.add(key)
        faces.append((a, b, c))
    with pc.atomic_open(out) as f:
        f.write(f"# stanford-bunny decimated by vertex clustering, cell {cell}\n")
        for s in sums:
            f.write(f"v {s[0] / s[3]:.6f} {s[1] / s[3]:.6f} {s[2] / s[3]:.6f}\n")
        for a, b, c in faces:
            f.write(f"f {a + 1} {b + 1} {c + 1}\n")
    return len(faces)


def bunny_grid_scene(n, mesh=BUNNY):
    """n bunnies (scale 10: about 1.55 x 1.5 x 1.2 units) on a k x k grid on a floor."""
    s = base_scene()
    k = math.ceil(math.sqrt(n))
    spacing = 1.8
    extent = k * spacing
    objs = []
    for i in range(n):
        gx, gz = i % k, i // k
        x = (gx - (k - 1) / 2) * spacing + 0.17
        z = -(gz - (k - 1) / 2) * spacing
        objs.append({"mesh": mesh, "material": "bunny", "shading": "phong",
                     "transform": {"translate": [x, -0.33, z], "scale": 10}})
    objs.append({"mesh": FLOOR, "material": "floor", "shading": "phong",
                 "transform": {"scale": [max(1.0, extent / 10), 1.0, max(1.0, extent / 10)]}})
    s["objects"] = objs
    d = max(4.0, 1.25 * extent)
    s["camera"] = {"eye": [0.0, 0.55 * d + 0.5, 0.85 * d], "target": [0.0, 0.4, 0.0], "up": [0, 1, 0],
                   "fov_y": 40, "near": 0.1, "far": 4 * d + 50}
    return s


def lights_scene(n):
    s = base_scene()
    s["objects"][0]["mesh"] = BUNNY
    s["objects"][1]["mesh"] = FLOOR
    lights = [{"type": "ambient", "color": 0.08}]
    for i in range(n):
        a = 2 * math.pi * i / n
        lights.append({"type": "point", "position": [3.0 * math.cos(a), 3.0 + 0.5 * math.sin(3 * a), 3.0 * math.sin(a)],
                       "color": [1.0, 0.9 + 0.1 * math.cos(a), 0.8], "intensity": 14.0 / n})
    s["lights"] = lights
    return s


def layers_scene(n):
    s = base_scene(1280, 720)
    s["camera"] = {"eye": [0.0, 0.0, 5.0], "target": [0.0, 0.0, 0.0], "up": [0, 1, 0],
                   "fov_y": 40, "near": 0.1, "far": 50}
    s["materials"] = {f"glass{i}": {"kd": [0.3 + 0.7 * (i % 3 == 0), 0.3 + 0.7 * (i % 3 == 1), 0.3 + 0.7 * (i % 3 == 2)],
                                    "ks": 0.3, "ns": 32, "alpha": 0.2} for i in range(n)}
    s["objects"] = [{"primitive": "plane", "size": [12, 12], "material": f"glass{i}", "shading": "phong",
                     "transform": {"rotate": [1, 0, 0, 90], "translate": [0.0, 0.0, -0.05 * i]}}
                    for i in range(n)]
    s["lights"] = [{"type": "ambient", "color": 0.08},
                   {"type": "point", "position": [2.0, 3.5, 4.5], "color": [1.0, 0.97, 0.9], "intensity": 14}]
    s["render"] = {"reflection": "phong", "transparency": {"method": "linked-list", "max_layers": 64}, "samples": 1}
    return s


def sweep_points(name, quick):
    """[(size, label, scene_path, sets, extra_args)]"""
    pts = []
    if name == "triangles":
        os.makedirs(SCENES, exist_ok=True)
        for cell, label in ((0.0038, "dec10k"), (0.0019, "dec34k")):
            out = os.path.join(SCENES, f"bunny-{label}.obj")
            if not os.path.exists(out):
                decimate(BUNNY, cell, out)
            tris = len(read_obj(out)[1])
            pts.append((tris + 2, f"1 bunny decimated ({tris:,} tris)", write_scene(f"tri-{label}", bunny_grid_scene(1, out)), [], []))
        counts = [1, 4, 16, 36] if quick else [1, 4, 16, 36, 72, 144]
        for n in counts:
            pts.append((n * BUNNY_TRIS + 2, f"{n} bunnies", write_scene(f"tri-{n}", bunny_grid_scene(n)), [], []))
    elif name == "resolution":
        res = [(1280, 720), (1920, 1080), (3840, 2160)] + ([] if quick else [(5120, 2880), (7680, 4320)])
        for w, h in res:
            pts.append((w * h, f"{w}x{h}", pc.bench_scene("bunny-phong"), [f"image.width={w}", f"image.height={h}"], []))
    elif name == "lights":
        for n in ([1, 4, 16, 64] if quick else [1, 2, 4, 8, 16, 32, 64]):
            pts.append((n, f"{n} point lights", write_scene(f"lights-{n}", lights_scene(n)), [], []))
    elif name == "layers":
        for n in ([1, 4, 16, 64] if quick else [1, 2, 4, 8, 16, 32, 64]):
            pts.append((n, f"{n} layers", write_scene(f"layers-{n}", layers_scene(n)), [], []))
    elif name == "shadowmap":
        for r in ([512, 2048, 8192] if quick else [512, 1024, 2048, 4096, 8192]):
            pts.append((r, f"{r}^2", pc.bench_scene("bunny-shadow"),
                        [f"lights[1].shadow.resolution={r}", f"lights[3].shadow.resolution={r}"],
                        ["--rebuild-shadow-maps"]))
    else:
        raise SystemExit(f"scaling: unknown sweep {name}")
    return pts


SIZE_LABEL = {"triangles": "input triangles", "resolution": "pixels", "lights": "point lights",
              "layers": "transparent layers per pixel", "shadowmap": "shadow-map resolution (texels per side)"}


# ---- measurement -------------------------------------------------------------------

def run_child_rss(cmd, timeout):
    """Runs cmd, returns (output, peak RSS MiB) from wait4's rusage of that child alone."""
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=pc.ROOT)
    chunks = []
    deadline = time.time() + timeout
    # Read all output first (the child may block on a full pipe), then reap with wait4.
    for line in p.stdout:
        chunks.append(line)
        if time.time() > deadline:
            p.kill()
            break
    _, status, ru = os.wait4(p.pid, 0)
    p.returncode = os.waitstatus_to_exitcode(status)
    out = "".join(chunks)
    if p.returncode != 0:
        raise RuntimeError(f"command failed ({p.returncode}): {' '.join(cmd)}\n{out[-3000:]}")
    return out, ru.ru_maxrss / 1024.0


def measure(exe, pt, frames, warmup):
    size, label, scene, sets, extra = pt
    cmd = [exe, "bench", scene, "--frames", str(frames), "--warmup", str(warmup), *extra]
    for s in sets:
        cmd += ["--set", s]
    t0 = time.time()
    out, rss = run_child_rss(cmd, timeout=900)
    r = pc.parse_bench(out)
    r["rss_mib"] = rss
    r["seconds"] = time.time() - t0
    return r


def fit_slope(xs, ys):
    pts = [(math.log(x), math.log(y)) for x, y in zip(xs, ys) if x > 0 and y > 0]
    if len(pts) < 2:
        return float("nan")
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx if sxx else float("nan")


def group(stages):
    out = {}
    for k, v in stages.items():
        g = "shadow maps" if k.startswith("shadow map") else "transparency" if k.startswith("transparency") else k
        out[g] = out.get(g, 0.0) + v
    return out


def plot(sweep, rows, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        pc.log("scaling: matplotlib missing (pip install matplotlib): no plot")
        return False
    xs = [r["size"] for r in rows]
    fig, (ax, axm) = plt.subplots(1, 2, figsize=(11, 4.2))
    ys = [r["wall_ms"] for r in rows]
    ax.loglog(xs, ys, "o-", color="black", lw=2, label=f"frame (slope {fit_slope(xs, ys):.2f})")
    stage_names = {}
    for r in rows:
        for k, v in r["stages"].items():
            if k != "output":
                stage_names[k] = max(stage_names.get(k, 0), v)
    top = sorted(stage_names, key=lambda k: -stage_names[k])[:5]
    for k in top:
        sy = [r["stages"].get(k, float("nan")) for r in rows]
        ok = [(x, y) for x, y in zip(xs, sy) if y == y and y > 0]
        if len(ok) >= 2:
            ax.loglog([p[0] for p in ok], [p[1] for p in ok], ".--", lw=1,
                      label=f"{k} ({fit_slope([p[0] for p in ok], [p[1] for p in ok]):.2f})")
    ax.set_xlabel(SIZE_LABEL[sweep])
    ax.set_ylabel("ms per frame (median)")
    ax.set_title(f"clraster: time vs {SIZE_LABEL[sweep]}")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    rss = [r["rss_mib"] for r in rows]
    plan = [r["plan_mib"] for r in rows]
    axm.loglog(xs, rss, "o-", label=f"peak RSS (slope {fit_slope(xs, rss):.2f})")
    axm.loglog(xs, plan, "s--", label=f"planned buffers (slope {fit_slope(xs, plan):.2f})")
    axm.set_xlabel(SIZE_LABEL[sweep])
    axm.set_ylabel("MiB")
    axm.set_title("peak memory")
    axm.grid(True, which="both", alpha=0.3)
    axm.legend(fontsize=8)
    fig.tight_layout()
    os.makedirs(os.path.dirname(path), exist_ok=True)
    pc.save_figure(fig, path, dpi=90)
    plt.close(fig)
    return True


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sweeps", default="triangles,resolution,lights,layers,shadowmap")
    ap.add_argument("--frames", type=int, default=5)
    ap.add_argument("--warmup", type=int, default=1)
    ap.add_argument("--rounds", type=int, default=1, help="interleaved rounds over a sweep's points")
    ap.add_argument("--quick", action="store_true", help="fewer points per sweep, 3 frames")
    ap.add_argument("--plots", default=os.path.join(pc.ROOT, "docs", "performance"))
    ap.add_argument("--json")
    ap.add_argument("--doc")
    ap.add_argument("--build", default=pc.DEFAULT_BUILD)
    ap.add_argument("--no-build", action="store_true")
    a = ap.parse_args()
    if a.quick:
        a.frames = min(a.frames, 3)
    t_all = time.time()
    bdir = pc.ensure_clraster(a.build, no_build=a.no_build)
    exe = os.path.join(bdir, "clraster")
    info = pc.machine_info(exe)
    results = {}
    for sweep in [s.strip() for s in a.sweeps.split(",") if s.strip()]:
        t_sweep = time.time()
        pts = sweep_points(sweep, a.quick)
        runs = {i: [] for i in range(len(pts))}
        for i, pt in enumerate(pts):  # warm the program cache for every variant, untimed
            pc.run([exe, "bench", pt[2], "--frames", "1", "--warmup", "0", *pt[4]]
                   + [x for s in pt[3] for x in ("--set", s)], timeout=900)
        for rnd in range(a.rounds):
            for i, pt in enumerate(pts):
                r = measure(exe, pt, a.frames, a.warmup)
                runs[i].append(r)
                pc.log(f"scaling: {sweep}: {pt[1]}: {r['wall_ms']:.2f} ms/frame, peak RSS {r['rss_mib']:.0f} MiB "
                       f"({r['seconds']:.1f} s)")
        rows = []
        for i, pt in enumerate(pts):
            rr = runs[i]
            stages = {}
            for r in rr:
                for k, v in group(r["stages"]).items():
                    stages.setdefault(k, []).append(v)
            plan_kib = pc.clraster_plan_kib(exe, pt[2], pt[3])
            rows.append({"size": pt[0], "label": pt[1], "scene": os.path.relpath(pt[2], pc.ROOT), "sets": pt[3],
                         "wall_ms": pc.median([r["wall_ms"] for r in rr]),
                         "device_ms": pc.median([r["device_ms"] for r in rr]),
                         "rss_mib": max(r["rss_mib"] for r in rr), "plan_mib": plan_kib / 1024.0,
                         "triangles": rr[0].get("triangles"),
                         "stages": {k: pc.median(v) for k, v in stages.items()}})
        xs, ys = [r["size"] for r in rows], [r["wall_ms"] for r in rows]
        half = len(rows) // 2
        res = {"rows": rows, "slope": fit_slope(xs, ys), "slope_upper": fit_slope(xs[half:], ys[half:]),
               "slope_rss": fit_slope(xs, [r["rss_mib"] for r in rows]),
               "seconds": time.time() - t_sweep}
        png = os.path.join(a.plots, f"scaling-{sweep}.png")
        if plot(sweep, rows, png):
            res["plot"] = os.path.relpath(png, pc.ROOT)
        results[sweep] = res
        pc.log(f"scaling: {sweep}: slope {res['slope']:.2f} (upper half {res['slope_upper']:.2f}), "
               f"{res['seconds'] / 60:.1f} min")
    seconds = time.time() - t_all

    blocks = {}
    head = (f"Measured {pc.machine_line(info)}; `clraster bench --frames {a.frames} --warmup {a.warmup}` per point, "
            f"{a.rounds} round(s); script time {seconds / 60:.1f} min.")
    blocks["scaling-meta"] = [head]
    summary = ["| sweep | sizes | slope of ms (all points) | slope (upper half) | slope of peak RSS | minutes | plot |",
               "|---|---|---:|---:|---:|---:|---|"]
    for sweep, res in results.items():
        rows = res["rows"]
        summary.append(f"| {sweep} | {rows[0]['label']} .. {rows[-1]['label']} | {res['slope']:.2f} | "
                       f"{res['slope_upper']:.2f} | {res['slope_rss']:.2f} | {res['seconds'] / 60:.1f} | "
                       f"{'`' + res['plot'] + '`' if res.get('plot') else '-'} |")
        t = [f"| {SIZE_LABEL[sweep]} | point | ms/frame | device ms | main stages (ms) | peak RSS MiB | planned MiB |",
             "|---:|---|---:|---:|---|---:|---:|"]
        for r in rows:
            top = sorted(((k, v) for k, v in r["stages"].items() if k != "output"), key=lambda kv: -kv[1])[:4]
            t.append(f"| {r['size']:,} | {r['label']} | {r['wall_ms']:.2f} | {r['device_ms']:.2f} | "
                     + ", ".join(f"{k} {v:.1f}" for k, v in top) + f" | {r['rss_mib']:.0f} | {r['plan_mib']:.0f} |")
        blocks[f"scaling-{sweep}"] = t
    blocks["scaling"] = summary
    for k, v in blocks.items():
        print("\n".join(v))
        print()
    if a.json:
        with pc.atomic_open(a.json) as f:
            json.dump({"machine": info, "frames": a.frames, "warmup": a.warmup, "rounds": a.rounds,
                       "seconds": seconds, "sweeps": results}, f, indent=1)
    pc.fill_doc(a.doc, blocks)
    return 0


if __name__ == "__main__":
    sys.exit(main())
