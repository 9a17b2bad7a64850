#!/usr/bin/env bash
# From a fresh clone: install the packages, build with warnings as errors, run the whole test suite.
# Every GPU test runs on the default Vulkan device (lavapipe without a GPU) under the validation layer.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
"$root/tools/install-deps.sh"
"$root/tools/build.sh" -DVKMORPH_WERROR=ON
cd "$build"
ctest --output-on-failure -j "$(nproc)"
