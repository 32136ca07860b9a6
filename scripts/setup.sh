#!/usr/bin/env bash
# Installs the Debian 12 packages mmmsim needs (when run as root and something is missing),
# then configures and builds with CMake.  Usage: scripts/setup.sh [BUILD_DIR] [CMAKE_BUILD_TYPE] [cmake args…]
# MMMSIM_BUILD_TARGETS="mmmsim …" builds only those targets (scripts/demo.sh: the CLI, not the tests).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"
type="${2:-Release}"

packages=(
  build-essential cmake pkg-config
  libmujoco-dev libqhull-dev libmujoco-samples libeigen3-dev libglfw3-dev libopencv-dev libtinyxml2-dev
  libcli11-dev nlohmann-json3-dev libfmt-dev libceres-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libegl-dev libgl-dev xvfb xauth x11-utils
  clang libclang-rt-14-dev
  bc
  python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib
  slurm-wlm munge
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  if [[ $(id -u) -eq 0 ]]; then
    echo "setup: installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  else
    echo "setup: missing Debian packages (run as root to install): ${missing[*]}" >&2
    exit 2
  fi
fi

shift $(( $# < 2 ? $# : 2 ))
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE="$type" "$@" >/dev/null
# shellcheck disable=SC2086  # a list of target names
cmake --build "$build" -j"$(nproc)" ${MMMSIM_BUILD_TARGETS:+--target $MMMSIM_BUILD_TARGETS}
