#!/usr/bin/env bash
# The gallery's textured glTF model (docs/gallery.md): writes a texture
# (scripts/make-checker-texture.py --colors uv) and a glTF 2.0 model of
# ../shared/models/spot.obj using it (make_gltf.py) into OUTDIR, copies
# scene.json beside them and renders it to OUTDIR/textured-spot.png.
#   examples/textured-spot/render.sh [OUTDIR] [clraster render options, e.g. --width 160 --height 100]
# CLRASTER names the binary (default build/clraster). Skips (exit 0) without
# ../shared/models: the model is read from there, never copied into the repo.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
out="${1:-$root/build/textured-spot}"
[ $# -gt 0 ] && shift
model="$root/../shared/models/spot.obj"
if [ ! -f "$model" ]; then
  echo "textured-spot: $model not found (../shared/models is not beside the repository); skipping"
  exit 0
fi
bin="${CLRASTER:-$root/build/clraster}"
[ -x "$bin" ] || { echo "textured-spot: no clraster binary at $bin (build it, or set CLRASTER)" >&2; exit 1; }
mkdir -p "$out"
python3 "$root/scripts/make-checker-texture.py" "$out/spot-texture.png" --size 1024 --checks 16 --colors uv
python3 "$here/make_gltf.py" "$model" "$out/spot-texture.png" "$out/spot.gltf"
cp "$here/scene.json" "$out/scene.json"
"$bin" render "$out/scene.json" -o "$out/textured-spot.png" "$@"
