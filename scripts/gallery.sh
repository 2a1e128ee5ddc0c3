#!/usr/bin/env bash
# Renders the lecture gallery (every scenes/lecture/*.json, sorted by file
# name) with an already built clraster and assembles a labelled contact sheet
# with OpenImageIO's oiiotool. Builds nothing itself.
#
#   bash scripts/gallery.sh [CLRASTER [OUTDIR]] [--small | --width W --height H] [--columns N] [--jobs N] [--scenes DIR]
#
#   CLRASTER   the clraster binary (default: build/clraster)
#   OUTDIR     output directory (default: build/gallery); it receives
#              renders/<scene>.png  one image per scene, at the scene's own size
#                                   (or 1/4 of it with --small, or W x H)
#              tiles/<scene>.png    the render fitted into a tile, with its label
#              contact-sheet.png    the tiles in a grid
#   --small    render every scene at 1/4 of its width and height (CI)
#   --width W --height H   render every scene at W x H instead
#   --columns N            tiles per row (default 4)
#   --jobs N               scenes rendered at a time (default 2)
#   --scenes DIR           render DIR/*.json instead of scenes/lecture (tests)
#
# Layout (the e2e test relies on it): each tile is TILE_W x TILE_H pixels of
# image (400 x 250, or 160 x 100 with --small) above a LABEL_H pixel label
# band (28, or 16 with --small) holding the scene's x_title (or its file name)
# after its number; tiles are laid out in rows of --columns, PAD pixels apart
# (4, or 2 with --small): the sheet is
#   columns * TILE_W + (columns - 1) * PAD  by  rows * (TILE_H + LABEL_H) + (rows - 1) * PAD.
# A scene that fails to load or render makes the script fail (exit 1) with
# its log and name on stderr, once the scenes already started have finished.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
clraster="" outdir="" small=0 width="" height="" columns=4 jobs=2 scene_dir=""
while [ $# -gt 0 ]; do
  case "$1" in
    --small) small=1 ;;
    --width) width="${2:?--width needs a value}"; shift ;;
    --height) height="${2:?--height needs a value}"; shift ;;
    --columns) columns="${2:?--columns needs a value}"; shift ;;
    --jobs) jobs="${2:?--jobs needs a value}"; shift ;;
    --scenes) scene_dir="${2:?--scenes needs a directory}"; shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d'; exit 0 ;;
    -*) echo "gallery: unknown option $1" >&2; exit 2 ;;
    *) if [ -z "$clraster" ]; then clraster="$1"
       elif [ -z "$outdir" ]; then outdir="$1"
       else echo "gallery: unexpected argument $1" >&2; exit 2; fi ;;
  esac
  shift
done
clraster="${clraster:-$root/build/clraster}"
outdir="${outdir:-$root/build/gallery}"
scene_dir="${scene_dir:-$root/scenes/lecture}"
if [ -n "$width$height" ] && { [ -z "$width" ] || [ -z "$height" ]; }; then
  echo "gallery: --width and --height go together" >&2; exit 2
fi
for v in "$columns" "$jobs" ${width:+"$width"} ${height:+"$height"}; do
  [[ "$v" =~ ^[1-9][0-9]*$ ]] || { echo "gallery: '$v' is not a positive integer" >&2; exit 2; }
done
if [ "$small" = 1 ] && [ -n "$width" ]; then
  echo "gallery: --small and --width/--height exclude each other" >&2; exit 2
fi
[ -x "$clraster" ] || { echo "gallery: no clraster binary at $clraster (build it first)" >&2; exit 1; }
command -v oiiotool >/dev/null || { echo "gallery: oiiotool not found (Debian: openimageio-tools)" >&2; exit 1; }
command -v python3 >/dev/null || { echo "gallery: python3 not found" >&2; exit 1; }

if [ "$small" = 1 ]; then
  tile_w=160 tile_h=100 label_h=16 font_size=11 pad=2
else
  tile_w=400 tile_h=250 label_h=28 font_size=17 pad=4
fi
# oiiotool --text needs a font file; Debian's fonts-dejavu-core provides this one.
font=DejaVuSans
for f in /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf /usr/share/fonts/TTF/DejaVuSans.ttf; do
  [ -f "$f" ] && { font="$f"; break; }
done

shopt -s nullglob
scenes=("$scene_dir"/*.json)
shopt -u nullglob
[ ${#scenes[@]} -gt 0 ] || { echo "gallery: no scenes in $scene_dir" >&2; exit 1; }
mapfile -t scenes < <(printf '%s\n' "${scenes[@]}" | LC_ALL=C sort)

# Writes oiiotool's image whole or not at all, as clraster writes its own:
# oiiotool writes a temporary file beside OUT (its writers do not report
# every failed write: a PNG on a full disk "succeeds" truncated), which must
# decode completely (iinfo --stats reads every pixel) and is fsync'ed before
# it is renamed over OUT; on any failure OUT stays as it was.
oiio_write() {
  local out="$1" tmp
  shift
  tmp="$(dirname "$out")/.$(basename "$out" .png).tmp-$$-$RANDOM.png"
  if oiiotool "$@" -o "$tmp" && iinfo --stats "$tmp" >/dev/null 2>&1 && sync "$tmp" && mv -f "$tmp" "$out"; then
    return 0
  fi
  rm -f "$tmp"
  echo "gallery: cannot write $out (oiiotool failed, or the file did not read back whole)" >&2
  return 1
}

rm -rf "$outdir/renders" "$outdir/tiles" "$outdir/logs" "$outdir/contact-sheet.png"
mkdir -p "$outdir/renders" "$outdir/tiles" "$outdir/logs"

# Renders one scene and makes its tile; run in the background, output to a log.
make_tile() {
  local scene="$1" name info w h title number out tile
  local -a size=()
  name="$(basename "$scene" .json)"
  # Title (x_title, else the file name) and the image size, read from the scene.
  info="$(python3 -c '
import json, sys
s = json.load(open(sys.argv[1]))
print(s["image"]["width"], s["image"]["height"])
print(str(s.get("x_title", "")).replace("{", "(").replace("}", ")"))
' "$scene")" || { echo "cannot read the scene file"; return 1; }
  read -r w h <<<"$(sed -n 1p <<<"$info")"
  title="$(sed -n 2p <<<"$info")"
  [ -n "$title" ] || title="${name#*-}"
  number="${name%%-*}"
  if [ "$number" != "$name" ]; then title="$number  $title"; fi
  if [ "$small" = 1 ]; then
    size=(--width $(((w + 3) / 4)) --height $(((h + 3) / 4)))
  elif [ -n "$width" ]; then
    size=(--width "$width" --height "$height")
  fi
  out="$outdir/renders/$name.png"
  "$clraster" render "$scene" -o "$out" "${size[@]}" || { echo "clraster render failed"; return 1; }
  [ -s "$out" ] || { echo "clraster wrote no image"; return 1; }
  tile="$outdir/tiles/$name.png"
  # The render fitted into the tile (letterboxed if its aspect differs), pasted
  # onto a dark canvas with room for the label below it.
  oiio_write "$tile" "$out" --fit:pad=1 "${tile_w}x${tile_h}" \
      --pattern constant:color=0.09,0.09,0.1 "${tile_w}x$((tile_h + label_h))" 3 --paste +0+0 \
      --text:x=6:y=$((tile_h + label_h - label_h / 3)):size=$font_size:color=0.92,0.92,0.92:font="$font" "$title" \
      -d uint8 || { echo "oiiotool could not make the tile"; return 1; }
}

# Up to --jobs scenes at a time (program compilation dominates a cold start).
for scene in "${scenes[@]}"; do
  name="$(basename "$scene" .json)"
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  echo "gallery: $name"
  ( set +e; make_tile "$scene" >"$outdir/logs/$name.log" 2>&1; echo $? >"$outdir/logs/$name.rc" ) &
done
wait
tiles=()
failed=0
for scene in "${scenes[@]}"; do
  name="$(basename "$scene" .json)"
  if [ "$(cat "$outdir/logs/$name.rc" 2>/dev/null)" != 0 ] || [ ! -s "$outdir/tiles/$name.png" ]; then
    cat "$outdir/logs/$name.log" >&2 || true
    echo "gallery: scene $name ($scene) failed" >&2
    failed=1
  fi
  tiles+=("$outdir/tiles/$name.png")
done
[ "$failed" = 0 ] || exit 1
rm -rf "$outdir/logs"

n=${#tiles[@]}
rows=$(((n + columns - 1) / columns))
# Blank tiles fill the last row.
blanks=()
for ((i = n; i < rows * columns; ++i)); do
  # shellcheck disable=SC2054 # color=0,0,0 is one oiiotool argument
  blanks+=(--pattern constant:color=0,0,0 "${tile_w}x$((tile_h + label_h))" 3)
done
oiio_write "$outdir/contact-sheet.png" "${tiles[@]}" "${blanks[@]}" --mosaic:pad=$pad "${columns}x${rows}" -d uint8
echo "gallery: $n scenes, contact sheet $outdir/contact-sheet.png" \
     "($((columns * tile_w + (columns - 1) * pad)) x $((rows * (tile_h + label_h) + (rows - 1) * pad)))"
