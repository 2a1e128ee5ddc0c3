#!/usr/bin/env bash
# ctest entry ci.kernel_memcheck: out-of-bounds accesses inside the kernels.
# PoCL's CPU device runs kernels as native code in the process and allocates
# every buffer on the heap, so Valgrind's memcheck sees the kernels' loads and
# stores: a read or write outside a buffer (beyond memcheck's 16-byte red zones
# around each allocation, or into freed or unallocated memory) is reported
# with the kernel's source line. The kernels are built unoptimised with debug
# information (POCL_EXTRA_BUILD_FLAGS="-g -cl-opt-disable", so no access is
# optimised away), once outside memcheck to fill a private PoCL cache (LLVM
# under memcheck would take minutes per program), then each scene is rendered
# under memcheck at 64 x 48; any error fails.
# Valgrind's virtual CPU has no AVX-512, so on an AVX-512 host PoCL picks
# another target under Valgrind than outside it, misses that cache, and
# compiled every program under memcheck (over ctest's 30 minutes on a 2-core
# AVX-512 host): there the cache is filled under Valgrind's `--tool=none`
# (no instrumentation: 3 minutes a scene there instead of 10+), so both see
# the same CPU.
# --max-stackframe: unoptimised, a kernel's work-group function keeps every
# work-item's private values in one stack frame (sorted_blend's is 1.09 MB,
# long16 row temporaries for 16 work-items); without the flag memcheck does not
# treat that stack-pointer move as an allocation and reports each store into
# the frame as an invalid write on the thread's stack (1,000+ false reports,
# gone with the flag; heap buffers, where the kernels' arguments live, are
# checked either way).
#   kernel_memcheck.sh SOURCE_DIR CLRASTER WORK_DIR [all]
# Exit 77 (skipped) without valgrind. With `all` the scenes cover every kernel
# of the pipeline: vertex, per-vertex and per-face lighting, setup, bin,
# raster, shade, both output paths (PNG and EXR, with and without
# supersampling), shadow maps (cube, spot, area light), planar shadows,
# shadow volumes, and the three transparency methods (about 1.5-2 minutes a
# render on 2 cores: 20 minutes). Without it (the ctest entry) a subset of
# two that still runs every stage kernel, shadow volumes and linked lists.
set -euo pipefail
src=$1 clraster=$2 work=$3
command -v valgrind > /dev/null || { echo "kernel_memcheck: valgrind not installed: skipped"; exit 77; }
mkdir -p "$work"
export POCL_CACHE_DIR="$work/pocl" CLRASTER_CACHE_DIR=off POCL_MAX_PTHREAD_COUNT=1
export POCL_EXTRA_BUILD_FLAGS="-g -cl-opt-disable"
lecture="$src/scenes/lecture"
# scene|format|overrides (shadow maps shrunk to 64^2 texels and the area
# light to 4 samples: memcheck runs the unoptimised kernels ~50x slower)
small_map='lights[1].shadow.resolution=64'
renders=(
  "$src/scenes/default.json|png|"
  "$src/scenes/default.json|exr|"
  "$lecture/08-shading-fine.json|png|"
  "$lecture/18-perspective-correct.json|exr|"
  "$lecture/20-shadow-hard-point.json|png|$small_map"
  "$lecture/21-shadow-soft-area.json|png|$small_map;lights[1].shadow.area={\"size\":[1.6,1.6],\"samples\":4}"
  "$lecture/22-shadow-planar.json|png|"
  "$lecture/25-shadow-volume-camera-inside.json|png|"
  "$lecture/26-glass-spheres.json|png|"
  "$lecture/29-crossing-panes-sorted.json|png|"
  "$lecture/30-crossing-panes-weighted.json|png|"
)
if [ "${4:-}" != all ]; then
  # Two renders that still run every stage kernel: the shadow-volume scene
  # with a flat and a Gouraud object (per-face and per-vertex lighting, as in
  # the default scene) and the glass (linked lists, resolve).
  renders=("$lecture/25-shadow-volume-camera-inside.json|png|objects[1].shading=\"flat\";objects[2].shading=\"gouraud\""
    "${renders[8]}")
fi
warm=()
grep -q avx512f /proc/cpuinfo 2> /dev/null && warm=(valgrind -q --tool=none)
status=0
for r in "${renders[@]}"; do
  IFS='|' read -r scene ext overrides <<< "$r"
  args=(--width 64 --height 48)
  if [ -n "$overrides" ]; then
    IFS=';' read -r -a sets <<< "$overrides"
    for s in "${sets[@]}"; do args+=(--set "$s"); done
  fi
  name="$(basename "$scene" .json).$ext"
  out="$work/$name"
  "${warm[@]}" "$clraster" render "$scene" -o "$out" "${args[@]}" > "$work/warm.log" 2>&1 || {
    cat "$work/warm.log"
    exit 1
  }
  if valgrind -q --error-exitcode=99 --max-stackframe=16000000 --suppressions="$src/tests/ci/valgrind.supp" \
      "$clraster" render "$scene" -o "$out" "${args[@]}" > "$work/$name.log" 2>&1; then
    echo "kernel_memcheck: $name: no error"
  else
    echo "kernel_memcheck: $name: memcheck reported errors (or the render failed):"
    { grep -A12 -E "Invalid|uninitialised|error" "$work/$name.log" | head -60; } || true
    status=1
  fi
done
exit $status
