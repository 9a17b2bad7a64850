#!/usr/bin/env bash
# Development aid: times the original program's approach (the OpenGL 1.x immediate-mode baseline in
# /work/shared/baselines/original-gl, on Mesa llvmpipe) and vkmorph (lavapipe) in the same run, on the
# same mesh files, and prints the speed-up per vertex count and mode.
#
#   tools/bench-compare.sh [--counts "10194 40062 100000 1000000"] [--reps 3] [--vkmorph PATH]
#                          [--baseline DIR] [--out DIR] [--size 512x512] [--baseline-only]
#
# 1. Builds the baseline (its build.sh, into $BUILD_DIR, default /tmp/original-gl/build) unless its
#    binaries are there and newer than its sources; installs its Debian packages first when missing
#    (g++ libegl-dev libgl-dev libpng-dev libosmesa6-dev, as root or through sudo).  Generates each
#    UV-sphere -> rounded-cube pair with `meshgen pair N PREFIX` into $MESH_DIR (default
#    /tmp/seedgl-meshes, shared with the baseline's run.sh); meshgen picks the nearest count a UV sphere
#    allows, and the tables show that actual count.
# 2. Per count, REPS times, interleaved (baseline surface, baseline wire, then vkmorph, so that both
#    see the same load): `seedgl bench A B --size WxH --steps S --mode surface|wire --readback`
#    (S = 100, or 10 for >= 1,000,000 vertices, as run.sh does), then `vkmorph bench` on the same two
#    files (run_vkmorph_bench below: the one place that knows vkmorph's bench command line).
# 3. Takes the median over the REPS runs of the baseline's median_ms and of vkmorph's frame_ms
#    (GPU morph + cull + raster + readback) and serial_ms (host wall time of one frame done serially), and
#    compares them as ratios baseline / vkmorph:
#      baseline surface (GL_TRIANGLES, per-face normals, no points)  vs  vkmorph surface      goal >= 3x
#      baseline wire    (GL_LINES edges + GL_POINTS size 3)           vs  vkmorph wire+points  goal >= 5x
#      baseline wire                                                  vs  vkmorph wire         (shown for
#                                                                         information: it draws no points)
#    The baseline's median_ms is the host wall time of glClear + draw + glFinish + glReadPixels and
#    leaves out its CPU morph step, which is shown next to it (baseline_step_ms; microseconds to ~1 ms).
# 4. Prints the table and writes into --out (default /tmp/vkmorph-compare): compare.csv, compare.md
#    (for pasting into README), baseline_runs.csv (every seedgl line), baseline_detail.csv (with the
#    submit / finish / readback split), vkmorph_N_rR.csv (every vkmorph CSV) and compare.log (stderr).
#
# --baseline-only skips vkmorph (ratios left empty); VKMORPH_BENCH_ARGS adds arguments to vkmorph bench.
# Needs the baseline, which lives in the shared folder next to the project's checkout (/work/shared):
# a user's clone has no ../shared, so pass --baseline DIR there.  The machine's cores are shared:
# timings are noisy, read them as ratios from one run, and run it under `nice` next to other work.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

usage() {
  cat >&2 <<'EOF'
usage: tools/bench-compare.sh [--counts "10194 40062 100000 1000000"] [--reps 3] [--vkmorph PATH]
                              [--baseline DIR] [--out DIR] [--size 512x512] [--baseline-only]
  --counts     requested vertex counts (meshgen picks the nearest UV-sphere count)
  --reps       runs per configuration; the table shows the median (default 3)
  --vkmorph    vkmorph binary (default $VKMORPH, else build/vkmorph)
  --baseline   the original-gl baseline folder (default ../shared/baselines/original-gl next to the checkout)
  --out        output folder (default /tmp/vkmorph-compare)
  --size       frame size WxH (default 512x512)
  --baseline-only   time the baseline alone
EOF
  exit 2
}

counts="10194 40062 100000 1000000"
reps=3
vkmorph=${VKMORPH:-$root/build/vkmorph}
baseline=$root/../shared/baselines/original-gl
out=/tmp/vkmorph-compare
size=512x512
baseline_only=0
while [ $# -gt 0 ]; do
  case $1 in
    --counts | --reps | --vkmorph | --baseline | --out | --size)
      [ $# -ge 2 ] || { echo "bench-compare: $1 needs a value" >&2; usage; }
      case $1 in
        --counts) counts=$2 ;;
        --reps) reps=$2 ;;
        --vkmorph) vkmorph=$2 ;;
        --baseline) baseline=$2 ;;
        --out) out=$2 ;;
        --size) size=$2 ;;
      esac
      shift 2 ;;
    --baseline-only) baseline_only=1; shift ;;
    -h | --help) usage ;;
    *) echo "bench-compare: unknown argument: $1" >&2; usage ;;
  esac
done
counts=$(echo "$counts" | tr ',' ' ')
[ -n "${counts// /}" ] || { echo "bench-compare: --counts is empty" >&2; usage; }
for n in $counts; do
  [[ $n =~ ^[1-9][0-9]*$ ]] || { echo "bench-compare: bad vertex count: $n" >&2; usage; }
done
[[ $reps =~ ^[1-9][0-9]*$ ]] || { echo "bench-compare: bad --reps: $reps" >&2; usage; }
[[ $size =~ ^[1-9][0-9]*x[1-9][0-9]*$ ]] || { echo "bench-compare: bad --size: $size" >&2; usage; }
[ -f "$baseline/build.sh" ] && [ -f "$baseline/seedgl.cpp" ] || {
  echo "bench-compare: no baseline in $baseline (it lives in /work/shared/baselines/original-gl; pass --baseline DIR)" >&2
  exit 1
}
baseline=$(cd "$baseline" && pwd)
if [ "$baseline_only" = 0 ] && [ ! -x "$vkmorph" ]; then
  echo "bench-compare: no vkmorph binary at $vkmorph (build it, pass --vkmorph PATH, or --baseline-only)" >&2
  exit 1
fi

# ---- vkmorph invocation: ADJUST HERE when the `vkmorph bench` interface changes ----------------
# run_vkmorph_bench START.obj END.obj CSV
#   must write the bench CSV (header line; columns used here: device, vertices, mode, frame_ms,
#   serial_ms) with one row per mode, for the modes surface, wire and wire+points, at frame size $size.
#   --no-stream / --no-startup skip the probes that bench_command.cpp has now and this table does not use.
run_vkmorph_bench() {
  local extra=()
  read -ra extra <<<"${VKMORPH_BENCH_ARGS:-}"
  "$vkmorph" bench --model "$1" --model-end "$2" --modes surface,wire,wire+points --size "$size" \
    --csv "$3" --no-stream --no-startup "${extra[@]}"
}
# -------------------------------------------------------------------------------------------------

export BUILD_DIR=${BUILD_DIR:-/tmp/original-gl/build}
mesh=${MESH_DIR:-/tmp/seedgl-meshes}
seedgl=$BUILD_DIR/seedgl
mkdir -p "$out" "$mesh"
log=$out/compare.log
: >"$log"
rm -f "$out"/baseline_runs.csv "$out"/baseline_detail.csv "$out"/vkmorph_*_r*.csv "$out"/compare.csv "$out"/compare.md
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
say() { echo "$*" | tee -a "$log" >&2; }

# ---- the baseline: packages, build ---------------------------------------------------------------
built() {
  local f
  for f in seedgl meshgen; do
    [ -x "$BUILD_DIR/$f" ] && [ "$BUILD_DIR/$f" -nt "$baseline/$f.cpp" ] || return 1
  done
  [ "$BUILD_DIR/seedgl" -nt "$baseline/build.sh" ]
}
if ! built; then
  missing=()
  for p in g++ libegl-dev libgl-dev libpng-dev libosmesa6-dev; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo=sudo
    say "bench-compare: installing ${missing[*]}"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  fi
  say "bench-compare: building the baseline into $BUILD_DIR"
  sh "$baseline/build.sh" >>"$log" 2>&1 || { tail -n 20 "$log" >&2; echo "bench-compare: baseline build failed" >&2; exit 1; }
fi

steps_for() { if [ "$1" -ge 1000000 ]; then echo 10; else echo 100; fi; }
# median of the numbers on stdin (mean of the middle two for an even count); empty when there are none
isnum='^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$'
median() { grep -E "$isnum" | sort -g | awk '{ a[++n] = $1 } END { if (n) printf "%.6g\n", n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2 }' || true; }
# vkmorph_rows CSV -> "mode frame_ms serial_ms vertices" per row, then a line "#device NAME".
# Read by the header; extra fields (a device name with commas, unquoted) belong to the first column.
vkmorph_rows() {
  awk -F, '
    function get(name,   k) { k = col[name]; if (k == "") return ""; k = (k == 1) ? 1 : k + extra; return (k <= NF) ? $k : "" }
    function val(s) { gsub(/[ "]/, "", s); return s == "" ? "-" : s }
    { sub(/\r$/, "") }
    NR == 1 { for (k = 1; k <= NF; ++k) { h = $k; gsub(/^[ "]+|[ "]+$/, "", h); col[h] = k }; nh = NF; next }
    /^[ \t]*$/ { next }
    {
      extra = NF - nh; if (extra < 0 || col["device"] != 1) extra = 0
      if (col["device"] != "") { d = $1; for (k = 2; k <= 1 + extra; ++k) d = d "," $k; gsub(/^[ "]+|[ "]+$/, "", d); if (d != "") dev = d }
      print val(get("mode")), val(get("frame_ms")), val(get("serial_ms")), val(get("vertices"))
    }
    END { print "#device " dev }
  ' "$1"
}

say "# $(date -u +%FT%TZ) host: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), load $(cut -d' ' -f1-3 /proc/loadavg)"
renderer=$("$seedgl" info --size "$size" 2>>"$log" | sed -n 's/^GL_RENDERER=//p')
say "# baseline: $seedgl ($renderer), LP_NUM_THREADS=${LP_NUM_THREADS:-unset}, meshes in $mesh, $reps rep(s), --size $size --readback"
[ "$baseline_only" = 1 ] || say "# vkmorph: $vkmorph"
echo "model_a,model_b,vertices,edges,triangles,width,height,mode,readback,median_ms,mean_ms,min_ms,cpu_step_median_ms" \
  >"$out/baseline_runs.csv"

device=""
declare -A ACTUAL TRIS EDGES STEPS
for n in $counts; do
  prefix=$mesh/uv$n
  if [ -s "$prefix.info" ] && [ -s "${prefix}_sphere.obj" ] && [ -s "${prefix}_cube.obj" ]; then
    read -r _ act tris _ _ <"$prefix.info"
  else
    "$BUILD_DIR/meshgen" pair "$n" "$prefix" >"$prefix.info.tmp"
    mv "$prefix.info.tmp" "$prefix.info"
    read -r _ act tris _ _ <"$prefix.info"
  fi
  A=${prefix}_sphere.obj B=${prefix}_cube.obj
  ACTUAL[$n]=$act TRIS[$n]=$tris
  steps=$(steps_for "$act")
  STEPS[$n]=$steps
  say "# --- $n requested -> $act vertices, $tris triangles, $steps steps"
  for r in $(seq "$reps"); do
    msg="#   rep $r/$reps: baseline"
    for bm in surface wire; do
      line=$("$seedgl" bench "$A" "$B" --size "$size" --steps "$steps" --mode "$bm" --readback \
        --detail-csv "$out/baseline_detail.csv" --tag "compare-r$r" 2>>"$log") ||
        { tail -n 5 "$log" >&2; echo "bench-compare: seedgl bench failed ($n, $bm)" >&2; exit 1; }
      echo "$line" >>"$out/baseline_runs.csv"
      IFS=, read -r _ _ bv be _ _ _ _ _ bmed _ _ bstep <<<"$line"
      [ "$bv" = "$act" ] || say "# WARNING: seedgl reports $bv vertices, meshgen $act"
      EDGES[$n]=$be
      echo "$bmed" >>"$work/b_${n}_$bm.ms"
      echo "$bstep" >>"$work/b_${n}_$bm.step"
      msg+=" $bm $bmed ms"
    done
    if [ "$baseline_only" = 0 ]; then
      csv=$out/vkmorph_${n}_r$r.csv
      rc=0
      run_vkmorph_bench "$A" "$B" "$csv" >"$work/vk.out" 2>&1 || rc=$?
      cat "$work/vk.out" >>"$log"
      if [ "$rc" != 0 ] || [ ! -s "$csv" ]; then
        tail -n 10 "$work/vk.out" >&2
        echo "bench-compare: vkmorph bench failed (exit $rc) or wrote no CSV ($n vertices); adjust run_vkmorph_bench in $0" >&2
        exit 1
      fi
      msg+="; vkmorph frame_ms/serial_ms"
      vkmorph_rows "$csv" >"$work/rows"
      d=$(sed -n 's/^#device //p' "$work/rows")
      [ -z "$d" ] || device=$d
      while read -r m f s v; do
        case $m in surface | wire | wire+points) ;; *) continue ;; esac
        [ "$v" = "-" ] || [ "$v" = "$act" ] || say "# WARNING: vkmorph reports $v vertices for $m, meshgen $act"
        echo "$f" >>"$work/v_${n}_$m.frame"
        echo "$s" >>"$work/v_${n}_$m.serial"
        msg+=" $m $f/$s"
      done <"$work/rows"
    fi
    say "$msg"
  done
done
say "# load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"

# ---- the table ------------------------------------------------------------------------------------
med() { [ -f "$1" ] && median <"$1" || true; }
ratio() { [ -n "$1" ] && [ -n "$2" ] && awk -v a="$1" -v b="$2" 'BEGIN { if (b > 0) printf "%.2f", a / b }' || true; }
met() { # met RATIO GOAL INFO -> yes / no / (yes) / (no) / -
  local r=$1 g=$2 info=$3 v
  [ -n "$r" ] && [ -n "$g" ] || { echo "-"; return; }
  v=$(awk -v r="$r" -v g="$g" 'BEGIN { print (r >= g) ? "yes" : "no" }')
  if [ "$info" = 1 ]; then echo "($v)"; else echo "$v"; fi
}
csvout=$out/compare.csv
echo "vertices,triangles,edges,steps,vkmorph_mode,baseline_mode,baseline_ms,baseline_step_ms,vkmorph_frame_ms,ratio_frame,vkmorph_serial_ms,ratio_serial,goal,met_frame,met_serial" >"$csvout"
rows=()
times() { if [ -n "$1" ]; then echo "$1$2"; else echo "-"; fi; }  # a ratio with its sign, or -
f3() { [ -n "$1" ] && printf '%.3f' "$1" || true; }  # display format of a time in ms
for n in $counts; do
  vmodes="surface wire+points wire"
  [ "$baseline_only" = 0 ] || vmodes="surface wire+points"  # the wire row would repeat the baseline's wire
  for vm in $vmodes; do
    case $vm in
      surface) bm=surface goal=3 info=0 ;;
      wire+points) bm=wire goal=5 info=0 ;;
      wire) bm=wire goal=5 info=1 ;;
    esac
    b=$(med "$work/b_${n}_$bm.ms")
    bs=$(med "$work/b_${n}_$bm.step")
    vf=$(med "$work/v_${n}_$vm.frame")
    vs=$(med "$work/v_${n}_$vm.serial")
    rf=$(ratio "$b" "$vf")
    rs=$(ratio "$b" "$vs")
    mf=$(met "$rf" "$goal" "$info")
    ms=$(met "$rs" "$goal" "$info")
    g="${goal}x"
    [ "$info" = 0 ] || g="($g)"
    echo "${ACTUAL[$n]},${TRIS[$n]},${EDGES[$n]},${STEPS[$n]},$vm,$bm,$b,$bs,$vf,$rf,$vs,$rs,$g,$mf,$ms" >>"$csvout"
    rows+=("${ACTUAL[$n]}|$vm|$bm|$(f3 "$b")|${bs:+$(printf '%.4f' "$bs")}|$(f3 "$vf")|$rf|$(f3 "$vs")|$rs|$g|$mf|$ms")
  done
done

{
  printf '\n%9s  %-12s %-8s %11s %9s %10s %7s %10s %7s %6s %11s\n' vertices vkmorph baseline "baseline ms" "(step ms)" \
    "frame_ms" "ratio" "serial_ms" "ratio" "goal" "met f/s"
  for row in "${rows[@]}"; do
    IFS='|' read -r v vm bm b bs vf rf vs rs g mf ms <<<"$row"
    printf '%9s  %-12s %-8s %11s %9s %10s %7s %10s %7s %6s %11s\n' "$v" "$vm" "$bm" "${b:--}" "${bs:--}" "${vf:--}" \
      "$(times "$rf" x)" "${vs:--}" "$(times "$rs" x)" "$g" "$mf/$ms"
  done
  echo
  echo "baseline = seedgl median_ms (glClear + immediate-mode draw + glFinish + glReadPixels, host wall time; its CPU morph"
  echo "step, not included, in parentheses); frame_ms = vkmorph GPU morph+cull+raster+readback; serial_ms = vkmorph host wall"
  echo "time of one serial frame; ratio = baseline / vkmorph; goals: surface >= 3x, wire (edges+points) >= 5x against"
  echo "wire+points; the vkmorph wire row (no points) is for information, in parentheses."
} | tee "$work/table.txt"

md=$out/compare.md
{
  echo "Speed-up of vkmorph over the original program's approach (OpenGL 1.x immediate mode), same meshes, same run,"
  echo "$size with readback, median of $reps run(s) each; $(date -u +%F), $(nproc) cores, baseline on ${renderer:-llvmpipe}${device:+, vkmorph on $device}."
  echo
  echo "| vertices | vkmorph mode | baseline mode | baseline ms | vkmorph frame_ms | speed-up | vkmorph serial_ms | speed-up | goal | met |"
  echo "|---:|---|---|---:|---:|---:|---:|---:|---:|---|"
  for row in "${rows[@]}"; do
    IFS='|' read -r v vm bm b bs vf rf vs rs g mf ms <<<"$row"
    bml=$bm
    [ "$bm" = wire ] && bml="wire (edges + points)"
    printf '| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n' "$v" "$vm" "$bml" "${b:--}" "${vf:--}" "$(times "$rf" ×)" \
      "${vs:--}" "$(times "$rs" ×)" "${g/x/×}" "$mf / $ms"
  done
  echo
  stepmax=$(printf '%s\n' "${rows[@]}" | cut -d'|' -f5 | grep -E "$isnum" | sort -g | tail -n 1 || true)
  echo "baseline ms: host wall time of glClear + draw + glFinish + glReadPixels (its CPU morph step, excluded, takes"
  echo "at most ${stepmax:-?} ms here). frame_ms: vkmorph morph + cull + raster + readback on the GPU; serial_ms: vkmorph host"
  echo "wall time of one frame done serially. met: the frame_ms / serial_ms speed-up against the goal; in parentheses:"
  echo "vkmorph wire draws no points, so that row is for information."
} >"$md"
say "bench-compare: wrote $csvout, $md, $out/baseline_runs.csv, $out/baseline_detail.csv$([ "$baseline_only" = 1 ] || echo ", $out/vkmorph_*_r*.csv"), $log"
