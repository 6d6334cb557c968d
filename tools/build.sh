#!/usr/bin/env bash
# Configures and builds bnl-swarm into build/ (Release). Installs the Debian packages first.
# Usage: tools/build.sh [extra cmake -D options...]   Environment: BNL_BUILD_DIR (default build),
# BNL_TARGETS (default: all).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${BNL_BUILD_DIR:-$root/build}

bash "$root/tools/install_deps.sh"

generator=()
if command -v ninja >/dev/null 2>&1 && [ ! -f "$build_dir/Makefile" ]; then generator=(-G Ninja); fi
cmake -S "$root" -B "$build_dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "$@"
# shellcheck disable=SC2086
cmake --build "$build_dir" --parallel "$(nproc)" ${BNL_TARGETS:+--target $BNL_TARGETS}
