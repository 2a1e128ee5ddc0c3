#!/usr/bin/env bash
# ctest entry ci.tile_size_lanes: the image depends neither on the tile size
# nor on the kernels' lane width. Renders scenes at 160 x 90 to float EXR with
# 16 x 16 tiles and 16 lanes (`--lanes 16`) and with 16 x 8 tiles and 8 lanes
# (`--tile-height 8 --lanes 8`: host buffers, binning, raster work-items, the
# transparency work-groups and every per-lane kernel change shape, and every
# program is built with -DCLR_TILE_H_LOG2=3 -DCLR_LANES_LOG2=3), and requires
# `clraster compare` to report max abs 0 for each pair. (Both knobs at once:
# one cold compile per scene less; a failure names the scene, and rendering
# it with one knob at a time says which.)
#   tile_size.sh SOURCE_DIR SHARED_DIR CLRASTER WORK_DIR [all]
# With `all`: every project scene (scenes/, scenes/lecture/) and every
# benchmark scene whose models are present. Without it (the ctest entry, to
# keep the suite's time: every scene costs a cold compile of the 16 x 8,
# 8-lane programs) the scenes of tests/covering-scenes.txt, which between them run
# every kernel whose work depends on the tile shape.
set -euo pipefail
src=$1 shared=$2 clraster=$3 work=$4
mkdir -p "$work"
status=0 compared=0
if [ "${5:-}" = all ]; then
  scenes=("$src"/scenes/*.json "$src"/scenes/lecture/*.json "$shared"/bench-scenes/*.json)
else
  scenes=()
  while IFS= read -r line; do
    [[ -z "$line" || "$line" == \#* ]] || scenes+=("$src/$line")
  done < "$src/tests/covering-scenes.txt"
fi
for scene in "${scenes[@]}"; do
  [ -f "$scene" ] || continue
  name=$(basename "$scene" .json)
  a="$work/$name.16x16.exr" b="$work/$name.16x8.exr"
  if ! "$clraster" render "$scene" -o "$a" --width 160 --height 90 --lanes 16 > "$work/$name.log" 2>&1; then
    if [[ "$scene" == "$shared"/* ]] && grep -q "not found" "$work/$name.log"; then
      echo "tile_size: $name: skipped, $(tail -1 "$work/$name.log")"
      continue
    fi
    echo "tile_size: $name: the 16 x 16 render failed:"; cat "$work/$name.log"; status=1; continue
  fi
  "$clraster" render "$scene" -o "$b" --width 160 --height 90 --tile-height 8 --lanes 8 > "$work/$name.log" 2>&1 ||
    { echo "tile_size: $name: the 16 x 8, 8-lane render failed:"; cat "$work/$name.log"; status=1; continue; }
  result=$("$clraster" compare "$a" "$b" --no-flip | grep "max abs")
  compared=$((compared + 1))
  if [ "$result" != "max abs: 0" ]; then
    echo "tile_size: $name: 16 x 16 tiles at 16 lanes and 16 x 8 at 8 lanes differ ($result)"
    status=1
  fi
done
echo "tile_size: $compared scenes compared, status $status"
[ "$compared" -gt 0 ] || { echo "tile_size: no scene rendered"; exit 1; }
exit $status
