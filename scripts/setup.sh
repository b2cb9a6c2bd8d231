#!/usr/bin/env bash
# Installs the Debian 12 packages wrenchgrasp needs (only those missing), then configures and builds
# it in Release into build/. Idempotent: quiet when everything is already there. Run as root (or with
# sudo available) on Debian 12; only Debian's package registry is needed.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config git
  libmujoco-dev libmujoco-samples libeigen3-dev libompl-dev libfcl-dev liburdfdom-dev libtinyxml2-dev
  libosmesa6-dev libopencv-dev libapriltag-dev libqhull-dev libgtest-dev libbenchmark-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libyaml-cpp-dev nlohmann-json3-dev libsqlite3-dev libcli11-dev libspdlog-dev ffmpeg libpng-dev zlib1g-dev
  libglpk-dev liborocos-kdl-dev clang-format clang libclang-rt-14-dev libplplot-dev plplot-driver-cairo
  time jq
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

jobs="${WG_JOBS:-2}"
# configure when there is no complete configuration (a failed configure leaves a cache but no Makefile)
if [ ! -f build/CMakeCache.txt ] || [ ! -f build/Makefile ]; then
  echo "setup: configuring build/ (Release)"
  mkdir -p build
  if ! cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >build/configure.log 2>&1; then
    cat build/configure.log
    echo "setup: configuring failed (log: build/configure.log)" >&2
    exit 1
  fi
fi
# build quietly; show the log only when the build fails
if ! cmake --build build -j"$jobs" >build/build.log 2>&1; then
  tail -n 60 build/build.log
  echo "setup: the build failed (full log: build/build.log)" >&2
  exit 1
fi
mkdir -p out
