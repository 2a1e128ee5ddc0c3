#!/usr/bin/env bash
# Installs the Debian 12 packages clraster needs to build, render and test,
# and the one dependency Debian has no package for: NVIDIA's FLIP metric of
# `clraster compare` (PyPI flip-evaluator), into a virtual environment at
# /opt/clraster/venv (Debian's Python refuses pip installs of its own), which
# compare uses (CLRASTER_PYTHON overrides). Run as root on a fresh machine
# (the README's quick start does); what is already installed is left alone,
# so a second run costs nothing.
set -eu
pkgs=(
  cmake make g++ clang git python3 python3-numpy python3-matplotlib python3-venv python3-dev
  pocl-opencl-icd ocl-icd-opencl-dev opencl-clhpp-headers opencl-c-headers clinfo
  libglm-dev libopenimageio-dev openimageio-tools libxxhash-dev fonts-dejavu-core
  nlohmann-json3-dev libtinyobjloader-dev libcli11-dev libassimp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libembree-dev assimp-testmodels libclang-rt-14-dev valgrind clang-format ffmpeg
  libopenmpi-dev openmpi-bin
)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
venv=/opt/clraster/venv
flip_ok() { "$venv/bin/python3" -c "import flip_evaluator" 2>/dev/null; }
if [ ${#missing[@]} -eq 0 ] && flip_ok; then
  echo "install-deps: all ${#pkgs[@]} packages and flip-evaluator present"
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing: ${missing[*]} $(flip_ok || echo "flip-evaluator (PyPI, in $venv)"); run as root" >&2
  exit 1
fi
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
if ! flip_ok; then
  echo "install-deps: installing flip-evaluator (PyPI) into $venv"
  /usr/bin/python3 -m venv --system-site-packages "$venv"
  "$venv/bin/python3" -m pip install -q --disable-pip-version-check flip-evaluator
  flip_ok
fi
