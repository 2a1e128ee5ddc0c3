#!/usr/bin/env bash
# Second opinion on images: every bench scene rendered by clraster and by the
# peer renderer glref (OpenGL 4.5 on Mesa llvmpipe, ../shared/tools/glref),
# both as 8-bit PNG and as float EXR, compared with `clraster compare`
# (RMSE, PSNR, max abs, share of pixels over 1.5/255, SSIM, FLIP).
#
#   bash scripts/peer_images.sh [--clraster BIN] [--glref BIN] [--out DIR] [SCENE.json ...]
#
# Defaults: build/rel/clraster, build/glref/glref (built with glref's
# build.sh when absent), /tmp/clraster-peer-images, the six scenes of
# ../shared/bench-scenes. Prints one line per scene and format; the images
# stay in DIR. Exits 0 with a message when ../shared is absent.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
clraster="$root/build/rel/clraster" glref="$root/build/glref/glref" out=/tmp/clraster-peer-images
scenes=()
while [ $# -gt 0 ]; do
  case "$1" in
    --clraster) clraster="${2:?}"; shift ;;
    --glref) glref="${2:?}"; shift ;;
    --out) out="${2:?}"; shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d'; exit 0 ;;
    *) scenes+=("$1") ;;
  esac
  shift
done
shared="$root/../shared"
if [ ! -d "$shared/bench-scenes" ] || [ ! -f "$shared/models/stanford-bunny.obj" ]; then
  echo "peer_images.sh: ../shared/bench-scenes or ../shared/models is absent: nothing to compare" >&2
  exit 0
fi
[ ${#scenes[@]} -gt 0 ] || scenes=("$shared"/bench-scenes/*.json)
[ -x "$clraster" ] || { echo "peer_images.sh: no clraster at $clraster" >&2; exit 2; }
[ -x "$glref" ] || bash "$shared/tools/glref/build.sh" "$(dirname "$glref")" >/dev/null
mkdir -p "$out"

field() { awk -v k="$1" -F': ' '$1 == k { split($2, v, " "); print v[1] }'; }
printf '%-14s %-4s %12s %10s %10s %9s %8s %10s\n' scene fmt RMSE 'PSNR dB' 'max abs' 'over %' SSIM FLIP
for scene in "${scenes[@]}"; do
  name="$(basename "$scene" .json)"
  "$glref" "$scene" -o "$out/$name-glref.png" --exr "$out/$name-glref.exr" >/dev/null
  for fmt in png exr; do
    "$clraster" render "$scene" -o "$out/$name-clraster.$fmt" >/dev/null
    r="$("$clraster" compare "$out/$name-clraster.$fmt" "$out/$name-glref.$fmt" --diff "$out/$name-diff-$fmt.png")"
    over="$(printf '%s\n' "$r" | awk -F': ' '$1 == "over threshold" { split($2, v, "%"); print v[1] }')"
    printf '%-14s %-4s %12s %10s %10s %9s %8s %10s\n' "$name" "$fmt" "$(field RMSE <<<"$r")" \
      "$(field PSNR <<<"$r")" "$(field 'max abs' <<<"$r")" "$over" "$(field SSIM <<<"$r")" "$(field FLIP <<<"$r")"
  done
done
