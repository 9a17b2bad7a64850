#!/usr/bin/env bash
# Re-renders every golden image in tests/golden/ from the current code. Look at each changed PNG before
# committing it: a golden image is only as right as the eyes that approved it.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
"$root/tools/build.sh"
VKMORPH_UPDATE_GOLDENS=1 "$build/tests/vkmorph_gpu_tests" "[golden]"
git -C "$root" status --short tests/golden
