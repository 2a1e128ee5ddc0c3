#!/usr/bin/env bash
# ctest entry sanitize_host_kernels: configures a separate build with
# -DCLRASTER_SANITIZE=ON (AddressSanitizer + UBSan on all host code, -O1),
# builds only the given gtest targets and runs them. A unity build (16 sources
# per translation unit): measured 14.5 min against ~40 min for the separate
# files on the loaded 2-core host, as the headers (nlohmann-json, OpenCL C++,
# OIIO, GoogleTest) are parsed once per batch. It needs the names in
# anonymous namespaces to differ between the files of one target.
#   sanitize.sh SOURCE_DIR WORK_DIR TARGET...   (e.g. test_host test_kernels)
# Runtime options: ASan with leak detection for every binary. PoCL 3.1 runs
# under ASan as it is (no protect_shadow_gap=0 needed); its JIT-compiled
# kernels are not instrumented. When kernels are compiled (cold program cache)
# PoCL and LLVM keep ~3.5 MB of compiler state until exit, which LeakSanitizer
# reports: tests/ci/lsan.supp suppresses those two libraries only. UBSan stops
# at the first report (-fno-sanitize-recover=undefined in the build flags).
set -euo pipefail
src=$1 work=$2
shift 2
gen=()
command -v ninja > /dev/null && gen=(-G Ninja)
if [ ! -f "$work/CMakeCache.txt" ]; then
  cmake -S "$src" -B "$work" "${gen[@]}" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g1 -DNDEBUG" \
    -DCMAKE_C_FLAGS_RELEASE="-O1 -g1 -DNDEBUG" -DCLRASTER_SANITIZE=ON -DCLRASTER_BUILD_BENCH=OFF \
    -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=16 > "$work.configure.log" 2>&1 ||
    { cat "$work.configure.log"; exit 1; }
fi
cmake --build "$work" --target "$@" -j 2
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS="suppressions=$src/tests/ci/lsan.supp:print_suppressions=0"
status=0
for t in "$@"; do
  opts=halt_on_error=1:detect_leaks=1
  echo "sanitize: running $t (ASAN_OPTIONS=$opts)"
  # BuildLog.* compiles every planned program with PoCL, whose compiler
  # ASan does not instrument (the normal run checks its log): 60 s less.
  (cd "$src" && ASAN_OPTIONS=$opts GTEST_FILTER='-BuildLog.*' "$work/$t" --gtest_brief=1) || status=1
done
exit $status
