#!/usr/bin/env bash
# Texturing cost at 1920x1080 (docs/performance.md, "Textures"): the spot cow
# of bench/scenes/spot-textured.json untextured, with its 2048^2 map_kd under
# trilinear filtering, and under anisotropic 16, run alternately ROUNDS times
# (the machine is shared: medians of alternating runs); prints each run's
# median frame time and the medians' ratios to the untextured one.
#   bench/texture_cost.sh [CLRASTER_BINARY] [ROUNDS] [FRAMES]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$root/build/clraster} rounds=${2:-5} frames=${3:-10}
scene=$root/bench/scenes/spot-textured.json
declare -A sets=([untextured]="--set objects[0].material=spot_plain" [trilinear]=""
                 [aniso16]="--set materials.spot.texture_filter=anisotropic --set materials.spot.anisotropy=16")
declare -A times
for ((r = 0; r < rounds; ++r)); do
  for v in untextured trilinear aniso16; do
    # shellcheck disable=SC2086
    ms=$("$bin" bench "$scene" --frames "$frames" --warmup 2 ${sets[$v]} | awk '/^frames:/ {for (i = 1; i < NF; ++i) if ($i == "median") {print $(i + 1); exit}}')
    times[$v]+="$ms "
  done
done
median() { tr ' ' '\n' | grep -v '^$' | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
base=$(echo "${times[untextured]}" | median)
for v in untextured trilinear aniso16; do
  m=$(echo "${times[$v]}" | median)
  echo "$v: median $m ms (runs: ${times[$v]}) ratio $(awk -v a="$m" -v b="$base" 'BEGIN {printf "%.2f", a / b}')"
done
