#!/usr/bin/env bash
# How many distinct kernel programs a set of scenes compiles, and what the
# program cache saves: renders every scene (at a small size: the programs do
# not depend on it) with `render --stats` twice, first with an empty program
# cache (CLRASTER_CACHE_DIR) and an empty PoCL kernel cache (POCL_CACHE_DIR),
# then again with both warm, and prints per scene the programs, how many were
# built / loaded from disk and the compile time, then the totals and the
# number of distinct programs (distinct "program ..." labels = files in the cache).
#
#   bash bench/compile_counts.sh [CLRASTER] [SCENE.json ...]   (default: scenes/*.json scenes/lecture/*.json)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/bench/common.sh"
clraster="" scenes=()
for a in "$@"; do
  case "$a" in
    *.json) scenes+=("$a") ;;
    *) clraster="$a" ;;
  esac
done
clraster="$(clr_find_clraster compile_counts.sh "$clraster")"
[ ${#scenes[@]} -gt 0 ] || scenes=("$root"/scenes/*.json "$root"/scenes/lecture/*.json)

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export CLRASTER_CACHE_DIR="$work/clraster" POCL_CACHE_DIR="$work/pocl"
mkdir -p "$CLRASTER_CACHE_DIR" "$POCL_CACHE_DIR"

echo "# $(date -u '+%Y-%m-%d %H:%M UTC'), $(uname -n), $(nproc) cores"
"$clraster" devices | sed 's/^/# device: /' | head -1
printf '%-40s %8s %14s %10s %14s %10s\n' scene programs "first: built" "first ms" "again: disk" "again ms"
total1=0 total2=0
for pass in 1 2; do
  for scene in "${scenes[@]}"; do
    "$clraster" render "$scene" -o "$work/out.png" --width 160 --height 90 --stats > "$work/$pass-$(basename "$scene").txt"
  done
done
for scene in "${scenes[@]}"; do
  f1="$work/1-$(basename "$scene").txt" f2="$work/2-$(basename "$scene").txt"
  read -r n b1 ms1 < <(awk '/^compile: / { ms = $2; b = $4; sub(/^\(/, "", b) } /^  program / { n++ } END { print n, b, ms }' "$f1")
  read -r d2 ms2 < <(awk '/^compile: / { ms = $2; d = $6 } END { print d, ms }' "$f2")
  printf '%-40s %8d %14d %10.0f %14d %10.0f\n' "${scene#"$root"/}" "$n" "$b1" "$ms1" "$d2" "$ms2"
  total1="$(awk -v a="$total1" -v b="$ms1" 'BEGIN { print a + b }')"
  total2="$(awk -v a="$total2" -v b="$ms2" 'BEGIN { print a + b }')"
done
distinct="$(cat "$work"/1-*.txt | sed -n 's/^  program \(.*\) \(built\|disk-hit\) [0-9]* ms$/\1/p' | sort -u | wc -l)"
printf 'total compile: %.0f ms with empty caches, %.0f ms cached\n' "$total1" "$total2"
echo "distinct programs: $distinct (cache files: $(ls "$CLRASTER_CACHE_DIR" | grep -c '\.bin$'))"
echo "programs by file:"
cat "$work"/1-*.txt | sed -n 's/^  program \(.*\) \(built\|disk-hit\) [0-9]* ms$/\1/p' | sort -u |
  awk '{ print $1 }' | sort | uniq -c | awk '{ printf "  %-16s %d\n", $2, $1 }'
