#!/usr/bin/env python3
"""Plots of bench/quality_study.py's table: error against time per knob, with
the Pareto front (the settings no other setting beats in both) marked.

    python3 bench/plot_study.py [--csv docs/accuracy/study.csv] [--out docs/accuracy] [--metric rmse|flip]

Writes <out>/<scene>.png (one panel per sweep; the bunny's shadow sweep gets a
second panel with the shadow-map build added to the frame, as when the light
moves every frame; checker.png and spot.png are the texture-filter sweeps) and
<out>/presets.png (the three --quality presets on every scene). Needs numpy and matplotlib (Debian python3-numpy,
python3-matplotlib; scripts/install-deps.sh); the study itself does not.
"""
import argparse
import csv
import os
import re
import sys
from collections import OrderedDict

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import perf_common  # noqa: E402  (atomic_open: figures are written whole or not at all)

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("plot_study: matplotlib is missing (Debian python3-matplotlib, in scripts/install-deps.sh)")

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
METRICS = {"rmse": ("RMSE (linear RGB)", True), "flip": ("HDR-FLIP mean", True)}


def series_of(sweep, setting):
    """(series name, point label) so that one knob's values join into a line."""
    patterns = [
        (r"map (\d+) pcf (\d+)", lambda m: (f"map, PCF {m[2]}", m[1])),
        (r"(\w+) (\d+) seg", lambda m: (m[1], m[2])),
        (r"linked-list K=(\d+)", lambda m: ("linked-list", "K=" + m[1])),
        (r"samples (\d+)", lambda m: ("samples", m[1] + " spp")),
        (r"anisotropic (\d+)", lambda m: ("anisotropic", m[1] + " probes")),
    ]
    for pat, f in patterns:
        m = re.fullmatch(pat, setting)
        if m:
            return f(m)
    return setting, setting


def pareto(points):
    """Indices of the points not dominated in (time, error), sorted by time."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    front, best = [], float("inf")
    for i in order:
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    return front


def scale_axes(ax, xs, ys):
    """Log axes where the values span a decade or more, linear otherwise (few ticks)."""
    from matplotlib.ticker import NullFormatter
    for vals, set_scale, axis in ((xs, ax.set_xscale, ax.xaxis), (ys, ax.set_yscale, ax.yaxis)):
        vals = [v for v in vals if v > 0]
        if vals and max(vals) / min(vals) >= 8:
            set_scale("log")
            axis.set_minor_formatter(NullFormatter())
        else:
            axis.get_major_formatter().set_useOffset(False)


def panel(ax, rows, metric, title, add_maps=False):
    label, _ = METRICS[metric]
    xs = [float(r["ms_frame"]) + (float(r["map_ms"]) if add_maps else 0.0) for r in rows]
    ys = [max(float(r[metric]) if r[metric] not in ("", "nan") else np.nan, 1e-7) for r in rows]
    groups = OrderedDict()
    for i, r in enumerate(rows):
        name, plabel = series_of(r["sweep"], r["setting"])
        groups.setdefault(name, []).append((i, plabel))
    markers = "osD^vP*Xh<>"
    for gi, (name, members) in enumerate(groups.items()):
        idx = [i for i, _ in members]
        style = "-" if len(idx) > 1 else ""
        ax.plot([xs[i] for i in idx], [ys[i] for i in idx], style, marker=markers[gi % len(markers)],
                ms=5, lw=1, label=name)
        for i, plabel in members:
            if len(idx) > 1 or plabel != name:
                ax.annotate(plabel, (xs[i], ys[i]), textcoords="offset points", xytext=(3, 3), fontsize=6)
    valid = [i for i in range(len(rows)) if np.isfinite(ys[i])]
    front = [valid[j] for j in pareto([(xs[i], ys[i]) for i in valid])]
    if front:
        fx = [xs[i] for i in front]
        fy = [ys[i] for i in front]
        ax.step(fx, fy, where="post", color="k", ls="--", lw=0.8, alpha=0.6)
        ax.scatter(fx, fy, s=90, facecolors="none", edgecolors="k", lw=0.8, label="Pareto front", zorder=3)
    scale_axes(ax, [xs[i] for i in valid], [ys[i] for i in valid])
    ax.set_xlabel("ms/frame" + (" incl. shadow-map build" if add_maps else ""))
    ax.set_ylabel(label)
    ax.set_title(title, fontsize=9)
    ax.grid(True, which="both", alpha=0.25)
    ax.legend(fontsize=6, loc="best")
    return [rows[i]["setting"] for i in front]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--csv", default=os.path.join(ROOT, "docs", "accuracy", "study.csv"))
    ap.add_argument("--out", help="directory for the PNGs (default: the CSV's)")
    ap.add_argument("--metric", default="rmse", choices=sorted(METRICS))
    a = ap.parse_args()
    out = a.out or os.path.dirname(os.path.abspath(a.csv))
    os.makedirs(out, exist_ok=True)
    with open(a.csv) as f:
        rows = list(csv.DictReader(f))
    suffix = "" if a.metric == "rmse" else "-" + a.metric
    fronts = []
    scenes = list(OrderedDict.fromkeys(r["scene"] for r in rows))
    for scene in scenes:
        srows = [r for r in rows if r["scene"] == scene and r["sweep"] != "presets"]
        sweeps = list(OrderedDict.fromkeys(r["sweep"] for r in srows))
        panels = [(s, False) for s in sweeps]
        if any(float(r["map_ms"]) > 0 for r in srows if r["sweep"] == "shadows"):
            panels.insert(1, ("shadows", True))
        cols = min(3, len(panels))
        nrows = (len(panels) + cols - 1) // cols
        fig, axes = plt.subplots(nrows, cols, figsize=(5.2 * cols, 4.2 * nrows), squeeze=False)
        for ax, (sweep, maps) in zip(axes.flat, panels):
            title = f"{scene}: {sweep}" + (" (light moving: maps rebuilt every frame)" if maps else "")
            front = panel(ax, [r for r in srows if r["sweep"] == sweep], a.metric, title, maps)
            fronts.append((scene, sweep + (" (maps rebuilt)" if maps else ""), front))
        for ax in list(axes.flat)[len(panels):]:
            ax.axis("off")
        fig.suptitle(f"{scene}: error against the reference vs time per frame", fontsize=11)
        fig.tight_layout()
        path = os.path.join(out, f"{scene}{suffix}.png")
        perf_common.save_figure(fig, path, dpi=110)
        plt.close(fig)
        print("wrote", path)
    prows = [r for r in rows if r["sweep"] == "presets"]
    if prows:
        fig, ax = plt.subplots(figsize=(6.5, 4.5))
        label, _ = METRICS[a.metric]
        for scene in scenes:
            pr = [r for r in prows if r["scene"] == scene]
            xs = [float(r["ms_frame"]) for r in pr]
            ys = [max(float(r[a.metric]), 1e-7) for r in pr]
            ax.plot(xs, ys, "-o", label=scene)
            for r, x, y in zip(pr, xs, ys):
                ax.annotate(r["setting"], (x, y), textcoords="offset points", xytext=(4, 3), fontsize=7)
        scale_axes(ax, [float(r["ms_frame"]) for r in prows], [max(float(r[a.metric]), 1e-7) for r in prows])
        ax.set_xlabel("ms/frame (static lights)")
        ax.set_ylabel(label + " vs the 16-spp reference")
        ax.set_title("--quality draft / balanced / exact", fontsize=10)
        ax.grid(True, which="both", alpha=0.25)
        ax.legend(fontsize=8)
        fig.tight_layout()
        path = os.path.join(out, f"presets{suffix}.png")
        perf_common.save_figure(fig, path, dpi=110)
        plt.close(fig)
        print("wrote", path)
    for scene, sweep, front in fronts:
        print(f"Pareto front {scene} / {sweep}: " + ", ".join(front))


if __name__ == "__main__":
    main()
