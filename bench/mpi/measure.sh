#!/usr/bin/env bash
# Sequence renders alone and over MPI ranks on this machine (docs/performance.md,
# "Frames over MPI"): an orbit of ../shared/bench-scenes/heavy.json (1M
# triangles, two 2048 shadow maps) at 1280 x 720, rendered with
#   1 rank x 2 threads (no mpirun), 2 ranks x 1 thread, 2 ranks x 2 threads,
# REPS runs each, alternating, and the worker placements of 2 ranks x 1
# thread (clraster's: a CPU of its own per rank; the OS's; PoCL's pinning,
# which puts both ranks' worker on CPU 0; mpirun's --bind-to core); then the
# first frame (program build or cache load + prepare + render) per rank with
# a cold and a warm program cache directory (CLRASTER_CACHE_DIR).
#
#   bash bench/mpi/measure.sh [CLRASTER] [--frames N] [--reps R] [--out DIR]
#
#   CLRASTER   the clraster binary (default: build/rel/clraster, else build/clraster)
#   --frames N frames of the orbit per run (default 120); --reps R runs per configuration (default 3;
#              the cold-cache runs once)
#   --out DIR  where the frames, manifests and the raw table go (default: a temporary directory)
#
# Prints one line per run: configuration, frames/s over the run's wall time
# (mpirun start to end), steady frames/s (alone: 1 / the median seconds of
# a frame after the first; over MPI: the rate at which rank 0 hands out
# frames once every rank has had one), that median, and each rank's
# first-frame seconds; then the medians per
# configuration. The load average of the shared machine is printed with them.
set -eu
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
source "$root/bench/common.sh"
clraster="" frames=120 reps=3 out=""
while [ $# -gt 0 ]; do
  case "$1" in
  --frames) frames="$2"; shift 2 ;;
  --reps) reps="$2"; shift 2 ;;
  --out) out="$2"; shift 2 ;;
  *) clraster="$1"; shift ;;
  esac
done
clraster="$(clr_find_clraster measure.sh "$clraster")"
command -v mpirun > /dev/null || { echo "measure.sh: mpirun is missing (Debian openmpi-bin)" >&2; exit 2; }
heavy="$root/../shared/bench-scenes/heavy.json"
[ -f "$heavy" ] || { echo "measure.sh: $heavy is absent: nothing to run" >&2; exit 0; }
out="${out:-$(mktemp -d /tmp/clraster-mpi-bench.XXXXXX)}"
mkdir -p "$out"

# The heavy scene as an orbit of FRAMES frames around its target, its mesh
# paths made absolute so the copy can live anywhere.
python3 - "$heavy" "$out/orbit.json" "$frames" <<'EOF'
import json, math, os, sys
src, dst, frames = sys.argv[1], sys.argv[2], int(sys.argv[3])
scene = json.load(open(src))
base = os.path.dirname(os.path.abspath(src))
for o in scene["objects"]:
    if "mesh" in o:
        o["mesh"] = os.path.normpath(os.path.join(base, o["mesh"]))
cam = scene["camera"]
eye, target = cam.pop("eye"), cam.pop("target")
cam["orbit"] = {"center": target, "radius": math.hypot(eye[0] - target[0], eye[2] - target[2]),
                "height": eye[1] - target[1], "turns": 1}
scene["animation"] = {"fps": 24, "frames": [0, frames - 1]}
json.dump(scene, open(dst, "w"), indent=1)
EOF

warm_cache="$out/cache-warm"
mkdir -p "$warm_cache"
mpi=(mpirun --allow-run-as-root --oversubscribe)
size=(--width 1280 --height 720)
range="0:$((frames - 1))"

# summarise DIR WALL LABEL: one line from the run's manifest and claim log.
summarise() {
  python3 - "$1" "$2" "$3" <<'EOF'
import json, os, statistics, sys
from datetime import datetime
d, wall, label = sys.argv[1], float(sys.argv[2]), sys.argv[3]
m = [json.loads(l) for l in open(os.path.join(d, "manifest.jsonl"))]
claims = os.path.join(d, "claims.jsonl")
rank = {c["frame"]: c["rank"] for c in map(json.loads, open(claims))} if os.path.exists(claims) else {}
first, rest = {}, []
for e in m:  # manifest order is finishing order: a rank's first line is its first frame
    r = rank.get(e["frame"], 0)
    if r in first:
        rest.append(e["time"])
    else:
        first[r] = e["time"]
firsts = " ".join(f"r{r}={t:.2f}" for r, t in sorted(first.items()))
# Steady frames/s: alone, 1 / the median frame after the first; over MPI,
# the rate of hand-outs once every rank has had its first frame.
steady = 1 / statistics.median(rest)
if rank:
    t = sorted(datetime.fromisoformat(c["time"].replace("Z", "+00:00")).timestamp()
               for c in map(json.loads, open(claims)))[len(first):]
    steady = (len(t) - 1) / (t[-1] - t[0]) if len(t) > 2 and t[-1] > t[0] else float("nan")
print(f"{label:<24} {len(m)/wall:6.2f} frames/s  steady {steady:5.2f} frames/s  wall {wall:6.1f} s  "
      f"frame {statistics.median(rest):.3f} s  first {firsts}")
EOF
}

# run LABEL DIR COMMAND...: the command timed, then summarised; frames removed after.
run() {
  local label="$1" dir="$2"
  shift 2
  rm -rf "$dir"
  local t0 t1
  t0=$(date +%s.%N)
  "$@" > "$dir.log" 2>&1 || { echo "measure.sh: $label failed:" >&2; tail -5 "$dir.log" >&2; exit 1; }
  t1=$(date +%s.%N)
  summarise "$dir" "$(echo "$t1 - $t0" | bc)" "$label" | tee -a "$out/runs.txt"
  rm -f "$dir"/*.png
}

render=(render "$out/orbit.json" "${size[@]}" --frames "$range")
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
export CLRASTER_CACHE_DIR="$warm_cache"
"$clraster" render "$out/orbit.json" --width 64 --height 36 -o "$out/warmup.png" # fill the cache
: > "$out/runs.txt"
for rep in $(seq "$reps"); do
  run "1x2" "$out/r1x2" "$clraster" "${render[@]}" --threads 2 -o "$out/r1x2/f-%04d.png"
  run "2x1" "$out/r2x1" "${mpi[@]}" --bind-to none -np 2 "$clraster" "${render[@]}" --threads 1 \
    -o "$out/r2x1/f-%04d.png"
  run "2x2" "$out/r2x2" "${mpi[@]}" --bind-to none -np 2 "$clraster" "${render[@]}" --threads 2 \
    -o "$out/r2x2/f-%04d.png"
done
for rep in $(seq "$reps"); do
  run "2x1 os" "$out/p-os" "${mpi[@]}" --bind-to none -x POCL_AFFINITY=0 -np 2 "$clraster" "${render[@]}" \
    --threads 1 -o "$out/p-os/f-%04d.png"
  run "2x1 pocl-pinned" "$out/p-pocl" "${mpi[@]}" --bind-to none -x POCL_AFFINITY=1 -np 2 "$clraster" \
    "${render[@]}" --threads 1 -o "$out/p-pocl/f-%04d.png"
  run "2x1 mpirun-bind-core" "$out/p-bind" "${mpi[@]}" --bind-to core -np 2 "$clraster" "${render[@]}" \
    --threads 1 -o "$out/p-bind/f-%04d.png"
done
# First frames: 4 frames, cold (an empty cache directory: PoCL builds every
# program, a minute here) then warm; once, for the time a cold build takes.
short=(render "$out/orbit.json" "${size[@]}" --frames 0:3)
for rep in 1; do
  for np in 1 2; do
    cold="$out/cache-cold-$np-$rep"
    rm -rf "$cold"
    CLRASTER_CACHE_DIR="$cold" run "first cold ${np} rank" "$out/c$np" "${mpi[@]}" --bind-to none -np "$np" \
      "$clraster" "${short[@]}" --threads $((2 / np)) -o "$out/c$np/f-%04d.png"
    CLRASTER_CACHE_DIR="$cold" run "first warm ${np} rank" "$out/w$np" "${mpi[@]}" --bind-to none -np "$np" \
      "$clraster" "${short[@]}" --threads $((2 / np)) -o "$out/w$np/f-%04d.png"
  done
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "medians (of $reps runs):"
python3 - "$out/runs.txt" <<'EOF'
import re, statistics, sys
rows = {}
for line in open(sys.argv[1]):
    label = line[:24].strip()
    fps = float(re.search(r"([\d.]+) frames/s", line).group(1))
    frame = float(re.search(r"frame ([\d.]+) s", line).group(1))
    firsts = [float(x) for x in re.findall(r"r\d=([\d.]+)", line)]
    steady = float(re.search(r"steady +([\d.]+) frames/s", line).group(1))
    rows.setdefault(label, []).append((fps, steady, frame, max(firsts)))
for label, runs in rows.items():
    med = [statistics.median(r[i] for r in runs) for i in range(4)]
    print(f"{label:<24} {med[0]:6.2f} frames/s  steady {med[1]:5.2f}  frame {med[2]:.3f} s  "
          f"slowest first frame {med[3]:.2f} s")
EOF
