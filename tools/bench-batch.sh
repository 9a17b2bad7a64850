#!/usr/bin/env bash
# Per-job time of small jobs: one `vkmorph batch` process against one `vkmorph render --job` process per job.
#   tools/bench-batch.sh [JOBS] [REPEATS]      (vkmorph from $VKMORPH or build/vkmorph)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
vkmorph=${VKMORPH:-$root/build/vkmorph}
jobs=${1:-20}
repeats=${2:-5}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for i in $(seq 1 "$jobs"); do
  echo "{\"frames\": 2, \"size\": \"128x128\", \"mode\": \"surface+wire\", \"out\": \"$work/out$i\", \"quiet\": true}"
done > "$work/jobs.jsonl"
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
now() { date +%s.%N; }
batch=() separate=()
for r in $(seq 1 "$repeats"); do
  t0=$(now); "$vkmorph" batch -q "$work/jobs.jsonl"; t1=$(now)
  batch+=("$(echo "($t1 - $t0) * 1000 / $jobs" | bc -l)")
  t0=$(now)
  i=0
  while read -r line; do i=$((i + 1)); echo "$line" > "$work/job$i.json"; "$vkmorph" render --job "$work/job$i.json"; done < "$work/jobs.jsonl"
  t1=$(now)
  separate+=("$(echo "($t1 - $t0) * 1000 / $jobs" | bc -l)")
done
b=$(printf '%s\n' "${batch[@]}" | median)
s=$(printf '%s\n' "${separate[@]}" | median)
printf 'jobs=%d repeats=%d  ms per job (median): batch %.1f, one process per job %.1f, ratio %.2f\n' \
  "$jobs" "$repeats" "$b" "$s" "$(echo "$s / $b" | bc -l)"
