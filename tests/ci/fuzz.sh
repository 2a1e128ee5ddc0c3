#!/usr/bin/env bash
# ctest entry fuzz_scene_60s: builds the libFuzzer target tests/fuzz/fuzz_scene
# in its own build tree (clang++, -DCLRASTER_FUZZ=ON, only that target: the
# scene-loading sources, ~30 s on 2 cores) and runs it for SECONDS seconds on
# the seed corpus (tests/fuzz/make_corpus.py) plus tests/fuzz/regressions.
# A unity build (16 sources per unit, as tests/ci/sanitize.sh) to keep its time.
# Exit 77 (ctest SKIP_RETURN_CODE) when clang++ or libFuzzer is missing.
# A crash, hang (> 30 s per input: a maximal primitive alone takes ~6 s under
# ASan, more on a loaded machine), leak or sanitizer report fails the test;
# the input is left in WORK/artifacts/ (copy it to tests/fuzz/regressions/).
#   fuzz.sh SOURCE_DIR WORK_DIR SECONDS
set -euo pipefail
src=$1 work=$2 seconds=${3:-60}
cxx=$(command -v clang++ || command -v clang++-14 || true)
cc=$(command -v clang || command -v clang-14 || true)
if [ -z "$cxx" ] || [ -z "$cc" ]; then
  echo "fuzz: SKIP: clang++ not found"
  exit 77
fi
probe=$(mktemp -d)
trap 'rm -rf "$probe"' EXIT
printf 'extern "C" int LLVMFuzzerTestOneInput(const char*, unsigned long) { return 0; }\n' > "$probe/p.cpp"
if ! "$cxx" -fsanitize=fuzzer,address,undefined "$probe/p.cpp" -o "$probe/p" > "$probe/log" 2>&1; then
  echo "fuzz: SKIP: $cxx cannot link -fsanitize=fuzzer (libclang-rt-14-dev missing?):"
  cat "$probe/log"
  exit 77
fi
gen=()
command -v ninja > /dev/null && gen=(-G Ninja)
if [ ! -f "$work/build/CMakeCache.txt" ]; then
  cmake -S "$src" -B "$work/build" "${gen[@]}" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" \
    -DCMAKE_C_COMPILER="$cc" -DCLRASTER_FUZZ=ON -DCLRASTER_BUILD_TESTS=OFF -DCLRASTER_BUILD_BENCH=OFF \
    -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=16 > "$work.configure.log" 2>&1 ||
    { cat "$work.configure.log"; exit 1; }
fi
cmake --build "$work/build" --target fuzz_scene -j 2
mkdir -p "$work/corpus" "$work/artifacts"
rm -rf "$work/seed"
python3 "$src/tests/fuzz/make_corpus.py" "$src" "$work/seed"
cd "$work"
# One worker; -rss_limit_mb bounds a scene asking for huge tessellations.
exec "$work/build/fuzz_scene" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=4096 \
  -dict="$src/tests/fuzz/scene.dict" -artifact_prefix="$work/artifacts/" -print_final_stats=1 \
  "$work/corpus" "$work/seed" "$src/tests/fuzz/regressions"
