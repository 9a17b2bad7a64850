#!/usr/bin/env bash
# From a fresh clone: install the packages the tool needs, build the vkmorph executable alone (no tests, no
# examples) and render the built-in demo morph. Arguments go to `vkmorph render`.
#
# The build is optimised (-O2) without debug information, which takes about a third off a first build's compile
# time (docs/design.md, "Build time"); tools/build.sh and tools/test.sh keep it (RelWithDebInfo), and
# BUILD_TYPE=RelWithDebInfo gives it here too.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
"$root/tools/install-deps.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" "-DCMAKE_CXX_FLAGS_RELEASE=-O2 -DNDEBUG" \
  -DVKMORPH_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target vkmorph_cli
"$build/vkmorph" render "$@"
