#!/usr/bin/env bash
# Installs the Debian 12 packages clraster needs to build, render and test.
# Run as root on a fresh machine (the README's quick start does); a package
# that is already installed is left alone, so a second run costs nothing.
set -eu
pkgs=(
  cmake make g++ clang git python3 python3-numpy
  pocl-opencl-icd ocl-icd-opencl-dev opencl-clhpp-headers opencl-c-headers clinfo
  libglm-dev libopenimageio-dev openimageio-tools fonts-dejavu-core
  nlohmann-json3-dev libtinyobjloader-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libembree-dev assimp-testmodels libclang-rt-14-dev valgrind clang-format
)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#pkgs[@]} packages present"
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing Debian packages: ${missing[*]}; run as root" >&2
  exit 1
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
