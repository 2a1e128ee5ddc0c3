#!/usr/bin/env bash
# Renders the turntable example to OUT/frame-%04d.png and OUT/turntable.mp4
# (ffmpeg), resumable: run it again after an interruption and only the
# missing frames are rendered. Extra arguments go to clraster render
# (e.g. --width 320 --height 180).
#   examples/turntable/render.sh [OUT] [clraster render options...]
# Skips (exit 0) when ../shared/models/spot.obj is not there.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
out=${1:-turntable}
shift || true
if [ ! -f "$root/../shared/models/spot.obj" ]; then
  echo "turntable: skipped: needs ../shared/models/spot.obj beside the project" >&2
  exit 0
fi
bin=${CLRASTER:-$root/build/clraster}
exec "$bin" render "$here/turntable.json" --frames 0:95 -o "$out/frame-%04d.png" --resume --video "$out/turntable.mp4" "$@"
