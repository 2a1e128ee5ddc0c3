#!/usr/bin/env bash
# Whole-frame benchmark over the project's scenes: runs `clraster bench` (a
# frame loop that reuses programs and buffers; median/min/max per frame and
# per stage) on every scenes/*.json, scenes/lecture/*.json and the bare
# Stanford bunny (bench/scenes/bunny.json, skipped when ../shared/models is
# absent), all at one resolution, and prints one table row per scene.
#
#   bash bench/run_frames.sh [CLRASTER] [--frames N] [--warmup N] [--width W --height H] [--orbit] [SCENE.json ...]
#
#   CLRASTER   the clraster binary (default: build/rel/clraster, else build/clraster)
#   --frames N timed frames per scene (default 10); --warmup N untimed first (default 2)
#   --width W --height H   resolution of every scene (default 1920 x 1080)
#   --orbit    orbit the camera around its target (shadow maps are still built once)
#   SCENE.json ...         these scenes instead of the default list
#
# Columns: scene, input triangles, pixels, median wall ms per frame (enqueue
# to read-back), triangles/s and pixels/s at that median, the median device
# ms of the core stages, and "other" (every other stage: clear, vertex_light,
# face_light, shadow and transparency passes) as name=ms.
# Raw `clraster bench` output goes to $BENCH_LOG (default: a temporary file).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/bench/common.sh"
clraster="" frames=10 warmup=2 width=1920 height=1080 orbit="" scenes=()
while [ $# -gt 0 ]; do
  case "$1" in
    --frames) frames="${2:?--frames needs a value}"; shift ;;
    --warmup) warmup="${2:?--warmup needs a value}"; shift ;;
    --width) width="${2:?--width needs a value}"; shift ;;
    --height) height="${2:?--height needs a value}"; shift ;;
    --orbit) orbit="--orbit" ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d'; exit 0 ;;
    *.json) scenes+=("$1") ;;
    *) if [ -z "$clraster" ]; then clraster="$1"; else echo "run_frames.sh: unexpected argument $1" >&2; exit 2; fi ;;
  esac
  shift
done
clraster="$(clr_find_clraster run_frames.sh "$clraster")"

if [ ${#scenes[@]} -eq 0 ]; then
  scenes=("$root"/scenes/*.json "$root"/scenes/lecture/*.json)
  if [ -f "$root/../shared/models/stanford-bunny.obj" ]; then
    scenes+=("$root/bench/scenes/bunny.json")
  else
    echo "run_frames.sh: ../shared/models is absent: the bunny is skipped" >&2
  fi
fi

log="${BENCH_LOG:-$(mktemp)}"
: > "$log"
echo "# clraster bench --frames $frames --warmup $warmup${orbit:+ $orbit} at ${width}x${height}, $(date -u '+%Y-%m-%d %H:%M UTC'), $(uname -n)"
"$clraster" devices | sed 's/^/# device: /' | head -1
printf '%-46s %9s %9s %9s %10s %10s %8s %8s %8s %8s %8s %8s  %s\n' \
  scene triangles pixels ms/frame tris/s pixels/s vertex setup bin raster shade output other
for scene in "${scenes[@]}"; do
  out="$("$clraster" bench "$scene" --frames "$frames" --warmup "$warmup" $orbit \
          --set "image.width=$width" --set "image.height=$height" 2>&1)" || {
    echo "run_frames.sh: $scene failed:" >&2; echo "$out" >&2; exit 1; }
  { echo "== $scene"; echo "$out"; } >> "$log"
  name="${scene#"$root"/}"
  echo "$out" | awk -v name="$name" '
    /^scene: / { for (i = 1; i <= NF; ++i) if ($(i) == "triangles") tris = $(i - 1);
                 split($3, wh, "x"); pixels = wh[1] * wh[2] }
    /^frames: / { for (i = 1; i <= NF; ++i) if ($(i) == "median") ms = $(i + 1) }
    /^  .* median / { line = $0; sub(/^  /, "", line); stage = line; sub(/ +median .*/, "", stage);
                      v = line; sub(/.* median +/, "", v); sub(/ ms.*/, "", v); med[stage] = v; order[++n] = stage }
    END {
      other = "";
      for (i = 1; i <= n; ++i) {
        s = order[i];
        if (s == "vertex" || s == "setup" || s == "bin" || s == "raster" || s == "shade" || s == "output") continue;
        key = s; gsub(/ /, "_", key);
        other = other (other == "" ? "" : " ") key "=" med[s];
      }
      sec = ms / 1000.0;
      printf "%-46s %9d %9d %9.2f %10.3g %10.3g %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f  %s\n", name, tris, pixels, ms,
             tris / sec, pixels / sec, med["vertex"], med["setup"], med["bin"], med["raster"], med["shade"],
             med["output"], other
    }'
done
echo "# raw output: $log"
