#!/usr/bin/env python3
"""Thread scaling of clraster (PoCL's workers) against glref (llvmpipe's threads).

    python3 bench/thread_scaling.py [--threads 1,2] [--rounds 3] [--frames 10] [--warmup 3]
                                    [--scenes bunny-phong,bunny-shadow] [--model 4,8,16]
                                    [--clraster PATH] [--glref PATH] [--no-build] [--doc docs/performance.md]

For each scene, R rounds of: for each thread count n, glref with LP_NUM_THREADS=n
and clraster with POCL_MAX_PTHREAD_COUNT=n (shadow maps rebuilt every frame, as
glref does), frame medians as in bench/compare-peer. Where the machine has fewer
cores than a count asked for, that count is not run: instead, from the measured
1- and 2-thread times, each tool's frame time is fitted to Amdahl's law,
T(n) = T1 (s + (1 - s) / n), and the ratio clraster / glref is extrapolated to
--model thread counts. The table says which rows are measured and which modelled.
--doc fills the block thread-scaling.
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import perf_common as pc  # noqa: E402


def serial_share(t1, t2):
    """Amdahl's serial share s from T(1) and T(2): T2 / T1 = s + (1 - s) / 2."""
    return min(1.0, max(0.0, 2.0 * t2 / t1 - 1.0))


def amdahl(t1, s, n):
    return t1 * (s + (1.0 - s) / n)


def has_shadow_maps(path):
    with open(path) as f:
        scene = json.load(f)
    return any(isinstance(l.get("shadow"), dict) and l["shadow"].get("method", "map") == "map"
               for l in scene.get("lights", []))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--frames", type=int, default=10)
    ap.add_argument("--warmup", type=int, default=3)
    ap.add_argument("--scenes", default="bunny-phong,bunny-shadow")
    ap.add_argument("--model", default="4,8,16", help="thread counts to extrapolate to")
    ap.add_argument("--clraster")
    ap.add_argument("--glref")
    ap.add_argument("--no-build", action="store_true")
    ap.add_argument("--doc")
    a = ap.parse_args()
    glref = a.glref or pc.ensure_glref()
    clraster = a.clraster or os.path.join(pc.ensure_clraster(no_build=a.no_build), "clraster")
    cores = os.cpu_count() or 1
    counts = [int(x) for x in a.threads.split(",") if int(x) <= cores]
    if 1 not in counts or 2 not in counts:
        sys.exit("thread_scaling: the model needs measured 1- and 2-thread runs (--threads 1,2 on 2+ cores)")
    info = pc.machine_info(clraster)
    rows = []
    for name in [s.strip() for s in a.scenes.split(",") if s.strip()]:
        path = name if name.endswith(".json") else pc.bench_scene(name)
        name = os.path.splitext(os.path.basename(path))[0]
        extra = ["--rebuild-shadow-maps"] if has_shadow_maps(path) else []
        pc.clraster_bench(clraster, path, 1, 0)  # program cache filled, untimed
        times = {n: {"glref": [], "clraster": []} for n in counts}
        for rnd in range(a.rounds):
            for n in counts:
                os.environ["LP_NUM_THREADS"] = str(n)
                os.environ["POCL_MAX_PTHREAD_COUNT"] = str(n)
                times[n]["glref"].append(pc.glref_bench(glref, path, a.frames, a.warmup)["wall_ms"])
                times[n]["clraster"].append(pc.clraster_bench(clraster, path, a.frames, a.warmup, extra=extra)["wall_ms"])
                pc.log(f"thread_scaling: {name} round {rnd + 1} threads {n}: glref {times[n]['glref'][-1]:.1f} ms, "
                       f"clraster {times[n]['clraster'][-1]:.1f} ms")
        med = {n: {t: pc.median(v) for t, v in d.items()} for n, d in times.items()}
        for n in counts:
            rows.append((name, n, "measured", med[n]["glref"], med[n]["clraster"]))
        s_g = serial_share(med[1]["glref"], med[2]["glref"])
        s_c = serial_share(med[1]["clraster"], med[2]["clraster"])
        for n in [int(x) for x in a.model.split(",") if x]:
            if n in counts:
                continue
            rows.append((name, n, f"model (serial share glref {s_g:.2f}, clraster {s_c:.2f})",
                         amdahl(med[1]["glref"], s_g, n), amdahl(med[1]["clraster"], s_c, n)))
    for k in ("LP_NUM_THREADS", "POCL_MAX_PTHREAD_COUNT"):
        os.environ.pop(k, None)
    table = [f"Measured {pc.machine_line(info)}; {a.rounds} interleaved rounds, --frames {a.frames} --warmup "
             f"{a.warmup}, shadow maps rebuilt every frame; `python3 bench/thread_scaling.py`.", "",
             "| scene | threads | how | glref ms | clraster ms | ratio |", "|---|---:|---|---:|---:|---:|"]
    for name, n, how, g, c in rows:
        table.append(f"| {name} | {n} | {how} | {g:.1f} | {c:.1f} | {c / g:.2f} |")
    print("\n".join(table))
    pc.fill_doc(a.doc, {"thread-scaling": table})
    return 0


if __name__ == "__main__":
    sys.exit(main())
