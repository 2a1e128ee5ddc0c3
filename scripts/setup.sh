#!/usr/bin/env bash
# The README's set-up, on a fresh Debian 12 machine as root: the Debian
# packages, the CMake build (library, CLI, tests, bench) in build/, the shared
# program cache (`clraster warm`), and the
# Python module in the virtual environment .venv (made with the python3 on
# PATH; Debian's own pip refuses system installs). pip builds the module from
# pyproject.toml with the build tools it installs in .venv first, and links the
# libraries of build/ instead of compiling them again. A second run only
# rebuilds what changed.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
# The machine's shared program cache (/var/cache/clraster; every user's first
# render reads it after their own): the programs of the default scene and, when
# ../shared/bench-scenes is there, of the bench scenes, built now so that a
# first render compiles nothing (docs/performance.md, "Time to first image").
# Not fatal: without it a first render compiles what it needs.
warm_scenes=(scenes/default.json)
if [ -d ../shared/bench-scenes ] && [ -d ../shared/models ]; then
  warm_scenes+=(../shared/bench-scenes/*.json)
fi
./build/clraster warm "${warm_scenes[@]}" || echo "setup: the shared program cache was not filled (see above)"
if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
.venv/bin/python -m pip install --quiet --upgrade pip
.venv/bin/python -m pip install --quiet "scikit-build-core>=0.10" "pybind11>=2.10"
.venv/bin/python -m pip install --quiet --no-build-isolation ".[test,examples]"
echo "setup: build/clraster, the C++ package (cmake --install build --prefix P), and .venv/bin/python -c 'import clraster'"
