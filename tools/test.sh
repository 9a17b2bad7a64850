#!/usr/bin/env bash
# From a fresh clone: install the packages, build with warnings as errors, run the whole test suite; then build
# again with AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/) and run the whole suite under them, leak
# checking on; then fuzz each libFuzzer target for a short while (tools/fuzz.sh). Every GPU test runs on the default
# Vulkan device (lavapipe without a GPU) under the validation layer. The normal build has the Python module
# (-DVKMORPH_PYTHON=ON) and runs its pytest tests; the sanitizer build leaves it out (an uninstrumented interpreter
# cannot load an ASan-built extension without libasan preloaded).
#
# SANITIZE=0 skips the sanitizer pass, FUZZ_SECONDS=0 the fuzzing (default 30 seconds per target).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
asan_build=${ASAN_BUILD_DIR:-$root/build-asan}
stage() { echo "test.sh: $1 ($(date +%T))" >&2; }

"$root/tools/install-deps.sh" --test
stage "build and test"
"$root/tools/build.sh" -DVKMORPH_WERROR=ON -DVKMORPH_BUILD_TESTS=ON -DVKMORPH_PYTHON=ON
(cd "$build" && ctest --output-on-failure -j "$(nproc)")

if [ "${SANITIZE:-1}" != 0 ]; then
  stage "build and test with AddressSanitizer + UndefinedBehaviorSanitizer"
  # -O1 -g1 (line tables: enough for the reports) compiles in about half the time of -O2 -g, and asserts stay on.
  # GCC's -Wmaybe-uninitialized gives false positives under -fsanitize=address (in <regex>, which Catch2 uses);
  # every other warning is still an error.
  BUILD_DIR=$asan_build BUILD_TYPE=Debug "$root/tools/build.sh" -DVKMORPH_WERROR=ON -DVKMORPH_BUILD_TESTS=ON -DVKMORPH_SANITIZE=ON \
    "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g1" -DCMAKE_CXX_FLAGS=-Wno-maybe-uninitialized
  # The Vulkan loader unloads the validation layer before the leak check; keep_loaded.so keeps it mapped so that
  # its leaks can be named (see the file). It is preloaded ahead of libasan, hence verify_asan_link_order=0.
  cc -O2 -shared -fPIC -Wall -Wextra -Werror -o "$asan_build/keep_loaded.so" "$root/tools/sanitizers/keep_loaded.c"
  # Any report fails: exit code 99 for ASan and LeakSanitizer (distinct from vkmorph's own 1 and 2, so a test that
  # expects a failure cannot mistake one for it); UBSan aborts (built with -fno-sanitize-recover). The CLI runs
  # that the tests start inherit all of it. tools/sanitizers/lsan.supp names the one library whose leaks are
  # suppressed, and why; none is vkmorph's. Not strict_string_checks: it makes strtol and the like check the
  # whole rest of the buffer on every call, so parsing one long OBJ line becomes quadratic.
  (
    export LD_PRELOAD="$asan_build/keep_loaded.so"
    export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:exitcode=99:verify_asan_link_order=0:detect_stack_use_after_return=1:check_initialization_order=1"
    export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:report_error_type=1"
    export LSAN_OPTIONS="suppressions=$root/tools/sanitizers/lsan.supp:print_suppressions=0"
    cd "$asan_build" && ctest --output-on-failure -j "$(nproc)"
  )
fi

if [ "${FUZZ_SECONDS:-30}" != 0 ]; then
  stage "fuzz"
  "$root/tools/fuzz.sh" "${FUZZ_SECONDS:-30}"
fi
stage "done"
