#!/usr/bin/env bash
# From a fresh clone: install the packages, build, and render the built-in demo morph.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install-deps.sh"
"$root/tools/build.sh"
"${BUILD_DIR:-$root/build}/vkmorph" render "$@"
