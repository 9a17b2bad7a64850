#!/usr/bin/env bash
# Checks that the layers of src/ point one way and that the library knows no command line:
#   - each layer includes only the layers below it (the table below), and <vulkan/...> only where the device is;
#   - the command line (src/cli) and the Python module (src/python) include their own headers and the public header
#     <vkmorph/vkmorph.hpp>, nothing else;
#   - the public header includes only the core value types (written into it when installed) and system headers;
#   - no getenv and no command-line flag ("--name") in a string outside src/cli.
# Prints each breach and exits 1 if there is any.      check-layers.sh [SOURCE_DIR]
set -uo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
cd "$root/src" || exit 2
status=0
fail() { echo "check-layers: $1" >&2; status=1; }

declare -A allowed=(
  [core]="core"
  [mesh]="core mesh"
  [correspond]="core mesh correspond"
  [gpu]="core gpu"
  [morph]="core mesh correspond morph"
  [render]="core mesh gpu morph render"
  [io]="core io"
  [vkmorph]="core mesh correspond gpu morph render io vkmorph"
  [cli]="cli"
  [python]="python"
)
for layer in "${!allowed[@]}"; do
  [ -d "$layer" ] || { fail "src/$layer is missing"; continue; }
  while IFS=: read -r file line text; do
    included=$(sed -E 's/.*#include "([^"]*)".*/\1/' <<<"$text")
    dir=${included%%/*}
    [ "$included" = "shared.h" ] && dir=shaders # the shaders' structs: for the device layers only
    if [[ " cli python " == *" $layer "* ]] && [ "$included" = "vkmorph/vkmorph.hpp" ]; then continue; fi
    case " ${allowed[$layer]} " in
      *" $dir "*) ;;
      *) [ "$dir" = shaders ] && [[ " gpu render vkmorph " == *" $layer "* ]] ||
           fail "src/$file:$line: $layer includes \"$included\"" ;;
    esac
  done < <(grep -rn '#include "' "$layer" --include='*.h' --include='*.hpp' --include='*.cpp')
done
for layer in core mesh correspond morph io cli python; do
  grep -rn '#include <vulkan/' "$layer" --include='*.h' --include='*.cpp' | while IFS= read -r hit; do
    echo "check-layers: src/$hit: $layer knows no Vulkan" >&2
    echo x
  done | grep x >/dev/null && status=1 # not grep -q: leaving early would kill the loop by SIGPIPE, and pipefail hide the hit
done
if grep -n '#include "' vkmorph/vkmorph.hpp | grep -v '"core/'; then fail "the public header includes more than core/"; fi
for header in $(grep -o '#include "core/[a-z_]*\.h"' vkmorph/vkmorph.hpp | sed -E 's/.*"(.*)"/\1/'); do
  if grep -n '#include "' "$header" | grep -v '"core/'; then fail "$header (in the public header) includes more than core/"; fi
  if grep -n '#include <glm\|#include <vulkan' "$header"; then fail "$header (in the public header) includes a library"; fi
done
while IFS= read -r hit; do fail "src/$hit: getenv outside the command line"; done \
  < <(grep -rn 'getenv' . --include='*.h' --include='*.hpp' --include='*.cpp' | grep -v '^\./cli/' | sed 's|^\./||')
while IFS= read -r hit; do fail "src/$hit: a command-line flag named outside the command line"; done \
  < <(grep -rnE '"[^"]*--[a-z][a-z-]+' . --include='*.h' --include='*.hpp' --include='*.cpp' | grep -v '^\./cli/' |
      sed 's|^\./||')
[ $status -eq 0 ] && echo "check-layers: the layers point one way"
exit $status
