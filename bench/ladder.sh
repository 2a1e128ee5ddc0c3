#!/usr/bin/env bash
# The feature ladder ("simulate only what the scene calls for"): what each
# feature costs when a scene turns it on. bench/ladder/NN-*.json are one scene
# growing one feature per step: the opaque Phong bunny on a floor at 1920x1080
# with one point light -> + spot light -> + a shadow map on it -> + PCF 3 ->
# + a shadow volume on the point light -> + linked-list transparency (three
# spheres) -> + 4 samples per pixel. Each step runs `clraster bench` and
# `clraster plan`; the table shows the median frame time, its change from the
# previous step (of the medians), the fastest frame (less disturbed by other
# load on a shared machine) and the device memory the plan allocates (the sum of the
# buffers `clraster plan` lists; geometry inputs and bin lists not included)
# and the number of distinct kernel programs the renderer built or loaded
# (the plan's programs plus the depth-only / stencil / mask variants and the
# shadow-pass programs the passes pick themselves).
#
#   bash bench/ladder.sh [CLRASTER] [--frames N] [--warmup N] [--width W --height H]
#
#   CLRASTER   the clraster binary (default: build/rel/clraster, else build/clraster)
#   --frames N timed frames per step (default 10); --warmup N (default 2)
#   --width W --height H   override the steps' 1920 x 1080
#
# Needs ../shared/models/stanford-bunny.obj (exits 0 with a message when absent).
# ms/frame is the wall time of a frame (enqueue to read-back) on a warm
# renderer: the shadow map is built in the warm-up frames and reused, as in
# an animation with a moving camera and static lights; the shadow volume is
# rebuilt every frame.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/bench/common.sh"
clraster="" frames=10 warmup=2 size=()
while [ $# -gt 0 ]; do
  case "$1" in
    --frames) frames="${2:?--frames needs a value}"; shift ;;
    --warmup) warmup="${2:?--warmup needs a value}"; shift ;;
    --width) size+=(--set "image.width=${2:?--width needs a value}"); shift ;;
    --height) size+=(--set "image.height=${2:?--height needs a value}"); shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d'; exit 0 ;;
    *) if [ -z "$clraster" ]; then clraster="$1"; else echo "ladder.sh: unexpected argument $1" >&2; exit 2; fi ;;
  esac
  shift
done
clraster="$(clr_find_clraster ladder.sh "$clraster")"
clr_need_bunny ladder.sh

where="at the steps' size"; [ ${#size[@]} -eq 0 ] || where="with ${size[*]}"
echo "# clraster bench --frames $frames --warmup $warmup $where, $(date -u '+%Y-%m-%d %H:%M UTC'), $(uname -n), $(nproc) cores"
"$clraster" devices | sed 's/^/# device: /' | head -1
printf '%-22s %9s %10s %9s %10s %8s %10s %10s %9s\n' step triangles ms/frame "min ms" "delta ms" "delta %" device_ms "memory MiB" programs
prev=""
for scene in "$root"/bench/ladder/*.json; do
  step="$(basename "$scene" .json)"
  plan="$("$clraster" plan "$scene" ${size[@]+"${size[@]}"})"
  kib="$(echo "$plan" | awk '/^buffers:/ { b = 1; next } /^[a-z]/ { b = 0 }
                             b && match($0, / [0-9]+ KiB /) { s += substr($0, RSTART + 1, RLENGTH - 6) }
                             END { print s + 0 }')"
  out="$("$clraster" bench "$scene" --frames "$frames" --warmup "$warmup" ${size[@]+"${size[@]}"} 2>&1)" || {
    echo "ladder.sh: $step failed:" >&2; echo "$out" >&2; exit 1; }
  read -r tris ms lo dev programs < <(echo "$out" | awk '
    /^scene: / { for (i = 1; i <= NF; ++i) if ($(i) == "triangles") t = $(i - 1) }
    /^compile: / { for (i = 1; i <= NF; ++i) { if ($(i) == "built,") b = $(i - 1); if ($(i) == "from") c = $(i - 1) }
                   sub(/^\(/, "", b) }
    /^frames: / { for (i = 1; i <= NF; ++i) { if ($(i) == "median") m = $(i + 1); if ($(i) == "device") d = $(i + 1)
                                               if ($(i) == "(min") { l = $(i + 1); sub(/,/, "", l) } } }
    END { print t, m, l, d, b + c }')
  if [ -z "$prev" ]; then
    delta="-" pct="-"
  else
    delta="$(awk -v a="$ms" -v b="$prev" 'BEGIN { printf "%+.2f", a - b }')"
    pct="$(awk -v a="$ms" -v b="$prev" 'BEGIN { printf "%+.0f%%", 100 * (a - b) / b }')"
  fi
  printf '%-22s %9s %10.2f %9.2f %10s %8s %10.2f %10.1f %9s\n' "$step" "$tris" "$ms" "$lo" "$delta" "$pct" "$dev" \
    "$(awk -v k="$kib" 'BEGIN { print k / 1024 }')" "$programs"
  prev="$ms"
  if [ -n "${LADDER_VERBOSE:-}" ]; then echo "$out" | sed 's/^/    /'; fi
done
