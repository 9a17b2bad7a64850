#!/usr/bin/env bash
# Builds the libFuzzer targets (tools/fuzz/: clang, AddressSanitizer + UndefinedBehaviorSanitizer) into build-fuzz/
# (or $FUZZ_BUILD_DIR) and runs each for SECONDS (default 30), as many at a time as there are cores (each fuzzer
# is one process on one core), or only the targets named:
#
#   tools/fuzz.sh [SECONDS] [obj] [ply] [gltf] [job] [weight-map]
#
# Seeds: tests/data/obj/*.obj and data/models/suzanne.obj for obj, tools/fuzz/corpus/ply/ and gltf/ for ply and
# gltf, tools/fuzz/corpus/job/ for job,
# tools/fuzz/corpus/weight-map/ for weight-map; what the fuzzer
# finds beyond them stays in build-fuzz/corpus/TARGET/ for the next run. A crash, a leak, a hang (over -timeout
# seconds for one input) or a blow-up in memory stops the script with the input saved under
# build-fuzz/artifacts/TARGET/; make it a regression test (tests/data/fuzz-regressions/, see tests/mesh/
# test_fuzz_regressions.cpp). FUZZ_JOBS runs that many processes per target (default 1).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=30
if [[ ${1:-} =~ ^[0-9]+$ ]]; then
  seconds=$1
  shift
fi
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(obj ply gltf job weight-map)
build=${FUZZ_BUILD_DIR:-$root/build-fuzz}
jobs=${FUZZ_JOBS:-1}

"$root/tools/install-deps.sh" --fuzz
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DVKMORPH_FUZZ=ON -DVKMORPH_BUILD_TESTS=OFF >/dev/null
names=("${targets[@]//-/_}")
cmake --build "$build" -j "$(nproc)" --target "${names[@]/#/vkmorph_fuzz_}"

# One target: seeds copied into its corpus, the fuzzer run, its summary printed; the exit status says whether it
# found something.
fuzz_one() {
  local target=$1 seeds corpus artifacts log seed status done_line runs
  case $target in
    obj) seeds=("$root/tests/data/obj" "$root/data/models/suzanne.obj") ;;
    ply) seeds=("$root/tools/fuzz/corpus/ply") ;;
    gltf) seeds=("$root/tools/fuzz/corpus/gltf") ;;
    job) seeds=("$root/tools/fuzz/corpus/job") ;;
    weight-map) seeds=("$root/tools/fuzz/corpus/weight-map") ;;
  esac
  corpus=$build/corpus/$target
  artifacts=$build/artifacts/$target
  log=$build/fuzz-$target.log
  mkdir -p "$corpus" "$artifacts"
  # Seeds are copied rather than passed as corpus directories: libFuzzer would read every file of a directory
  # (the .mtl files, the CREDITS) and write what it finds into the first one.
  for seed in "${seeds[@]}"; do
    if [ -d "$seed" ]; then
      find "$seed" -maxdepth 1 -type f \( -name '*.obj' -o -name '*.json' -o -name '*.txt' -o -name '*.ply' -o -name '*.gltf' -o -name '*.glb' \) -exec cp -f {} "$corpus/" \;
    else
      cp -f "$seed" "$corpus/"
    fi
  done
  local fuzz_args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536
                   -dict="$root/tools/fuzz/$target.dict" -artifact_prefix="$artifacts/" -print_final_stats=1)
  [ "$jobs" -le 1 ] || fuzz_args+=(-fork="$jobs")
  echo "fuzz: $target for ${seconds}s ($log)" >&2
  status=0
  "$build/tools/fuzz/vkmorph_fuzz_${target//-/_}" "${fuzz_args[@]}" "$corpus" >"$log" 2>&1 || status=$?
  # The last status line ("#N DONE cov: C ft: F corp: ...") and the final statistics.
  done_line=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  echo "fuzz: $target: ${runs:-?} executions in ${seconds}s; ${done_line:-no status line}" >&2
  if [ "$status" -ne 0 ]; then
    tail -60 "$log" >&2
    echo "fuzz: $target FAILED (exit $status); inputs in $artifacts/" >&2
    return 1
  fi
}

for target in "${targets[@]}"; do
  case $target in
    obj | ply | gltf | job | weight-map) ;;
    *) echo "fuzz: unknown target '$target' (obj, ply, gltf, job, weight-map)" >&2; exit 2 ;;
  esac
done
# As many targets at a time as there are cores (fewer with FUZZ_JOBS processes each); every one runs to its end,
# and the script fails if any found something.
slots=$(( $(nproc) / jobs ))
[ "$slots" -ge 1 ] || slots=1
for target in "${targets[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$slots" ]; do
    wait -n || true
  done
  rm -f "$build/fuzz-$target.status"
  { if fuzz_one "$target"; then outcome=ok; else outcome=failed; fi; echo "$outcome" >"$build/fuzz-$target.status"; } &
done
wait
failed=()
for target in "${targets[@]}"; do
  [ "$(cat "$build/fuzz-$target.status" 2>/dev/null)" = ok ] || failed+=("$target")
done
[ ${#failed[@]} -eq 0 ] || { echo "fuzz: FAILED: ${failed[*]}" >&2; exit 1; }
