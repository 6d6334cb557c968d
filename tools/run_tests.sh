#!/usr/bin/env bash
# The project's test command (README "Quick start", and what .ci/run calls): installs the Debian
# packages, builds with warnings as errors, and runs every unit and loopback-DDS integration test.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${BNL_BUILD_DIR:-$root/build}

BNL_BUILD_DIR=$build_dir bash "$root/tools/build.sh" -DBNL_WERROR=ON
cd "$build_dir"
ctest --output-on-failure --parallel 2 --timeout 600 "$@"
