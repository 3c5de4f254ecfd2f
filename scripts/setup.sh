#!/usr/bin/env bash
# Installs the Debian 12 packages candela needs (idempotent) and builds Release into build/.
# Usage: scripts/setup.sh [extra cmake -D options]
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config git
  libembree-dev libtbb-dev libglm-dev nlohmann-json3-dev libcli11-dev libfmt-dev
  libopenexr-dev libstb-dev libtinyobjloader-dev libnanoflann-dev
  libassimp-dev libpugixml-dev libtinygltf-dev zlib1g-dev
  libopenvdb-dev libboost-dev python3-openvdb
  libgtest-dev libgmock-dev libbenchmark-dev
  libegl-dev libegl-mesa0 libgl1-mesa-dri libopengl-dev libgl-dev
  libglfw3-dev libimgui-dev xvfb xauth imagemagick lld fonts-dejavu-core
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib
)
scripts/apt_install.sh "${packages[@]}"

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build build
echo "setup: built build/candela"
