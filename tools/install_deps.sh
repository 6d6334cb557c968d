#!/usr/bin/env bash
# Installs every Debian package bnl-swarm needs to build, test, benchmark and plot.
# Idempotent: packages already present are skipped. Run as root (or with sudo available).
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  cyclonedds-dev cyclonedds-tools
  libeigen3-dev libfcl-dev libccd-dev libbox2d-dev
  libmujoco-dev libqhull-dev libgl-dev  # the last two: named by MuJoCo's CMake config
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libspdlog-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-matplotlib
  python3-yaml chromium
  pybind11-dev python3-pybind11 python3-dev python3-numpy  # the Python package bnl_swarm (python/)
  iproute2  # ip netns: the three-host test (tests/integration/swarm_multihost_test.cpp)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
echo "install_deps: installing ${missing[*]}"
"${sudo_cmd[@]}" apt-get update -q
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
