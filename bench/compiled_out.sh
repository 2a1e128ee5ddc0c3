#!/usr/bin/env bash
# "Simulate only what the scene calls for", checked against the build that
# cannot simulate anything else: the opaque base scene of the ladder
# (bench/ladder/00-base.json, no shadow, no transparency) rendered by the full
# build and by a build with shadows and transparency compiled out entirely
# (-DCLRASTER_WITH_SHADOWS=OFF -DCLRASTER_WITH_TRANSPARENCY=OFF). The two are
# run in alternation, ROUNDS times each, so drifting load on a shared machine
# hits both alike; the table gives the median over rounds of each round's
# median frame time and the ratio full / minimal (1.00 = the unused features
# cost nothing).
#
#   bash bench/compiled_out.sh [--full BIN] [--minimal BIN] [--rounds N] [--frames N] [--scene FILE]
#
# Defaults: build/rel/clraster; build/min/clraster (built here when absent:
#   cmake -S . -B build/min -G Ninja -DCMAKE_BUILD_TYPE=Release
#         -DCLRASTER_WITH_SHADOWS=OFF -DCLRASTER_WITH_TRANSPARENCY=OFF
#         -DCLRASTER_BUILD_TESTS=OFF -DCLRASTER_BUILD_BENCH=OFF);
#   5 rounds of 10 frames (2 warm-up) of bench/ladder/00-base.json.
# Needs ../shared/models/stanford-bunny.obj (exits 0 with a message when absent).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/bench/common.sh"
full="$root/build/rel/clraster" minimal="$root/build/min/clraster" rounds=5 frames=10
scene="$root/bench/ladder/00-base.json"
while [ $# -gt 0 ]; do
  case "$1" in
    --full) full="${2:?}"; shift ;;
    --minimal) minimal="${2:?}"; shift ;;
    --rounds) rounds="${2:?}"; shift ;;
    --frames) frames="${2:?}"; shift ;;
    --scene) scene="${2:?}"; shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d'; exit 0 ;;
    *) echo "compiled_out.sh: unexpected argument $1" >&2; exit 2 ;;
  esac
  shift
done
clr_need_bunny compiled_out.sh
[ -x "$full" ] || { echo "compiled_out.sh: no full build at $full" >&2; exit 2; }
if [ ! -x "$minimal" ]; then
  cmake -S "$root" -B "$root/build/min" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCLRASTER_WITH_SHADOWS=OFF \
    -DCLRASTER_WITH_TRANSPARENCY=OFF -DCLRASTER_BUILD_TESTS=OFF -DCLRASTER_BUILD_BENCH=OFF >/dev/null
  cmake --build "$root/build/min" --target clraster >/dev/null
  minimal="$root/build/min/clraster"
fi

median_of_run() { # BIN -> "median_ms device_ms"
  "$1" bench "$scene" --frames "$frames" --warmup 2 2>&1 | awk '/^frames: / {
    for (i = 1; i <= NF; ++i) { if ($(i) == "median") m = $(i + 1); if ($(i) == "device") d = $(i + 1) } }
    END { print m, d }'
}

full_ms=() min_ms=() full_dev=() min_dev=()
for ((r = 0; r < rounds; ++r)); do
  read -r m d < <(median_of_run "$full"); full_ms+=("$m"); full_dev+=("$d")
  read -r m d < <(median_of_run "$minimal"); min_ms+=("$m"); min_dev+=("$d")
done
median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
fm="$(median "${full_ms[@]}")" mm="$(median "${min_ms[@]}")"
fd="$(median "${full_dev[@]}")" md="$(median "${min_dev[@]}")"
echo "# $(basename "$scene"), $rounds alternating rounds x $frames frames, $(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc) cores"
printf '%-34s %10s %10s\n' build "ms/frame" "device ms"
printf '%-34s %10.2f %10.2f\n' "full (shadows + transparency)" "$fm" "$fd"
printf '%-34s %10.2f %10.2f\n' "minimal (both compiled out)" "$mm" "$md"
awk -v a="$fm" -v b="$mm" -v c="$fd" -v d="$md" 'BEGIN { printf "%-34s %10.3f %10.3f\n", "ratio full / minimal", a / b, c / d }'
echo "# per round, full: ${full_ms[*]}"
echo "# per round, minimal: ${min_ms[*]}"
