#!/usr/bin/env bash
# ctest entry package.consumer: the installed C++ package works for a project
# outside this tree. Installs this build into a fresh prefix, then
#  1. CMake: configures tests/consumer (find_package(clraster CONFIG)), builds
#     and runs it (it renders a scene built in memory and checks two pixels);
#  2. pkg-config: compiles the same source with `pkg-config --cflags --libs clraster`;
#  3. the installed CLI renders the default scene (kernels embedded: no source tree).
#   consumer.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -euo pipefail
src=$(cd "$1" && pwd) build=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" > "$work/install.log"
lib=$(ls "$prefix"/lib/libclraster.so.*.*.* 2> /dev/null | head -n 1)
[ -n "$lib" ] || { echo "consumer: no versioned libclraster.so under $prefix/lib"; exit 1; }
soname=$(objdump -p "$lib" | awk '/SONAME/ {print $2}')
echo "consumer: installed $(basename "$lib") (SONAME $soname)"
[ "$soname" = "libclraster.so.0" ] || { echo "consumer: unexpected SONAME '$soname'"; exit 1; }

cmake -S "$src/tests/consumer" -B "$work/cmake-build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  > "$work/configure.log" 2>&1 || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/cmake-build" > "$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
LD_LIBRARY_PATH="$prefix/lib" "$work/cmake-build/consumer"

export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
# shellcheck disable=SC2046 # pkg-config's flags are meant to split
c++ -std=c++20 "$src/tests/consumer/main.cpp" -o "$work/consumer-pc" $(pkg-config --cflags --libs clraster)
LD_LIBRARY_PATH="$prefix/lib" "$work/consumer-pc" > /dev/null

(cd "$work" && "$prefix/bin/clraster" render "$src/scenes/default.json" -o "$work/default.png" --width 64 --height 36)
[ -s "$work/default.png" ] || { echo "consumer: the installed CLI wrote no image"; exit 1; }
echo "consumer: CMake package, pkg-config and the installed CLI work"
