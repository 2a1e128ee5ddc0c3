#!/usr/bin/env bash
# Bit-identity check for refactors: renders every scene of the determinism
# suite (scenes/, scenes/lecture/, ../shared/bench-scenes/) at 160 x 90 into
# linear float EXRs, or compares two such directories pixel for pixel.
#   scripts/golden-images.sh render CLRASTER_BINARY OUT_DIR
#   scripts/golden-images.sh check DIR_BEFORE DIR_AFTER     (exit 1 on any difference)
# A scene that does not render here (missing models) is listed and skipped.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
case "${1:-}" in
render)
  bin=$2 out=$3
  mkdir -p "$out"
  for f in "$root"/scenes/*.json "$root"/scenes/lecture/*.json "$root"/../shared/bench-scenes/*.json; do
    [ -f "$f" ] || continue
    name=$(basename "$(dirname "$f")")_$(basename "$f" .json)
    if ! "$bin" render "$f" -o "$out/$name.exr" --width 160 --height 90 > "$out/$name.log" 2>&1; then
      echo "skipped $name: $(tail -n 1 "$out/$name.log")"
    fi
  done
  ;;
check)
  a=$2 b=$3 status=0 n=0
  for f in "$a"/*.exr; do
    name=$(basename "$f")
    n=$((n + 1))
    if [ ! -f "$b/$name" ]; then
      echo "missing in $b: $name"
      status=1
    elif ! idiff -q -fail 0 -failpercent 0 -warn 0 "$f" "$b/$name" > /dev/null 2>&1; then
      echo "differs: $name"
      status=1
    fi
  done
  echo "compared $n images: $([ $status -eq 0 ] && echo bit-identical || echo DIFFERENT)"
  exit $status
  ;;
*)
  echo "usage: $0 render CLRASTER_BINARY OUT_DIR | check DIR_BEFORE DIR_AFTER" >&2
  exit 2
  ;;
esac
