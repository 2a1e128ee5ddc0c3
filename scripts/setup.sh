#!/usr/bin/env bash
# The README's set-up, on a fresh Debian 12 machine as root: the Debian
# packages, the CMake build (library, CLI, tests, bench) in build/, and the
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
if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
.venv/bin/python -m pip install --quiet --upgrade pip
.venv/bin/python -m pip install --quiet "scikit-build-core>=0.10" "pybind11>=2.10"
.venv/bin/python -m pip install --quiet --no-build-isolation ".[test,examples]"
echo "setup: build/clraster, the C++ package (cmake --install build --prefix P), and .venv/bin/python -c 'import clraster'"
