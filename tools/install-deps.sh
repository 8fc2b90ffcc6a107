#!/usr/bin/env bash
# Installs the Debian 12 packages snookie needs, only those that are missing. Idempotent; run as
# root (or with sudo). Nothing is downloaded from anywhere but the Debian archive.
set -euo pipefail

packages=(
  g++ cmake ninja-build pkg-config
  libbullet-dev          # collision geometry and rigid-body integration (bullet-float64.pc)
  libeigen3-dev          # linear algebra
  libyaml-cpp-dev        # world and vehicle files
  nlohmann-json3-dev     # summary.json
  nettle-dev             # SHA-256 of the resolved world in summary.json
  libsqlite3-dev         # batch results
  libopenmpi-dev openmpi-bin  # batch runs over several processes and machines (mpirun)
  clang-format           # the formatting check of .ci/run
  libcli11-dev           # command line
  libspdlog-dev libfmt-dev  # logging and formatting
  libgtest-dev libgmock-dev # tests
  libbenchmark-dev       # benchmarks
  libassimp-dev          # obstacle meshes (OBJ, STL, PLY, glTF, OFF)
  libosmesa6-dev libpng-dev libstb-dev fonts-dejavu-core  # offscreen rendering, PNG, text
  ffmpeg                 # video encoding (frames piped to the command-line tool)
  python3-dev python3-numpy pybind11-dev python3-pytest  # the Python module and its tests
  python3-matplotlib     # the Python examples' plots
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present" >&2
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
