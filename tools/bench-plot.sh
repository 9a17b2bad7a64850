#!/usr/bin/env bash
# Plots the CSV that `vkmorph bench --csv FILE` writes, with gnuplot, into one PNG of two panels:
#   tools/bench-plot.sh BENCH.csv [OUT_PREFIX]        -> OUT_PREFIX.png (default ./bench.png)
#
#   (a) frame time (ms, median) against vertex count, log-log, one colour per mode (surface, wire,
#       wire+points, any other mode the CSV has): solid = frame_ms (morph+cull+raster+readback on the GPU),
#       dashed = pipelined_ms (steady-state per-frame time of the pipelined PNG path);
#   (b) throughput against vertex count, log-log, same colours: solid = raster_triangles_per_s,
#       dashed = morph_vertices_per_s.
# Rows whose `model` column is `generated` (the UV-sphere -> rounded-cube sweep) are drawn as lines
# through the vertex counts; rows of real models (`model` = the OBJ file name) are drawn as separate,
# unconnected points (filled diamond = frame_ms / raster_triangles_per_s, open diamond = pipelined_ms /
# morph_vertices_per_s) in the colour of their mode and labelled with the file name in panel (a).
# The title names the device (column `device`) and the frame size when the CSV has them.
#
# The CSV is read by its header line, so the column order may change; only `vertices`, `mode` and
# `frame_ms` are required, and empty cells (not measured) and non-positive values are left out.
# No quoting is expected, but a device name with commas in it, such as lavapipe's
# "llvmpipe (LLVM 15.0.6, 256 bits)", is read right either way: extra fields on a row are taken to be
# part of the first column, `device`.
# Needs gnuplot (Debian: gnuplot-nox; installed through apt-get, as root or with sudo, when missing);
# uses the pngcairo terminal when gnuplot has it, else png (no dashes there: dashed series are thin lines). PLOT_SIZE=W,H sets the image size
# (default 1000,1250).
set -euo pipefail

usage() {
  echo "usage: tools/bench-plot.sh BENCH.csv [OUT_PREFIX]   (writes OUT_PREFIX.png, default bench.png)" >&2
  exit 2
}
[ $# -ge 1 ] && [ $# -le 2 ] || usage
case $1 in -h | --help) usage ;; esac
csv=$1
prefix=${2:-bench}
[ -f "$csv" ] || { echo "bench-plot: no such file: $csv" >&2; exit 1; }
[ -n "$prefix" ] || usage
png=$prefix.png
size=${PLOT_SIZE:-1000,1250}

if ! command -v gnuplot >/dev/null 2>&1; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  echo "bench-plot: gnuplot missing; installing gnuplot-nox" >&2
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends gnuplot-nox >/dev/null
  command -v gnuplot >/dev/null 2>&1 || { echo "bench-plot: gnuplot still not found" >&2; exit 1; }
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Split the CSV into whitespace-separated data files, one pair per mode (index i in modes.txt):
#   gen_i.dat   vertices frame_ms pipelined_ms morph_vertices_per_s raster_triangles_per_s   (generated)
#   real_i.dat  the same columns, then the model name                                        (real models)
# NaN marks a value that is empty, non-numeric or <= 0.  meta.txt gets the devices and frame sizes.
awk -F, -v dir="$work" '
  BEGIN { nm = 0 }
  function num(s) { return (s ~ /^[ ]*[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?[ ]*$/ && s + 0 > 0) ? s + 0 : "NaN" }
  function get(name,   k) { k = col[name]; if (k == "") return ""; k = (k == 1) ? 1 : k + extra; return (k <= NF) ? $k : "" }
  { sub(/\r$/, "") }
  NR == 1 {
    for (k = 1; k <= NF; ++k) { h = $k; gsub(/^[ "]+|[ "]+$/, "", h); col[h] = k }
    nh = NF
    if (col["vertices"] == "" || col["mode"] == "" || col["frame_ms"] == "") {
      print "bench-plot: the header lacks vertices, mode or frame_ms: " $0 > "/dev/stderr"; bad = 1; exit 1
    }
    devfirst = (col["device"] == 1)
    next
  }
  /^[ \t]*$/ { next }
  {
    extra = NF - nh
    if (extra < 0) extra = 0
    if (extra > 0 && !devfirst) { if (++skipped <= 5) print "bench-plot: line " NR " has " NF " fields, the header " nh "; skipped" > "/dev/stderr"; next }
    dev = ""
    if (col["device"] != "") { dev = $1; for (k = 2; k <= 1 + extra; ++k) dev = dev "," $k; gsub(/^[ "]+|[ "]+$/, "", dev) }
    v = num(get("vertices")); mode = get("mode"); gsub(/^ +| +$/, "", mode)
    if (v == "NaN" || mode == "") { if (++skipped <= 5) print "bench-plot: line " NR ": no vertex count or mode; skipped" > "/dev/stderr"; next }
    model = get("model"); gsub(/^ +| +$/, "", model); if (model == "") model = "generated"
    if (!(mode in mi)) { mi[mode] = nm; order[nm++] = mode }
    line = v " " num(get("frame_ms")) " " num(get("pipelined_ms")) " " num(get("morph_vertices_per_s")) " " num(get("raster_triangles_per_s"))
    if (model == "generated") { print line > (dir "/gen_" mi[mode] ".dat"); ++ngen }
    else { gsub(/[ \t]/, "_", model); print line " " model > (dir "/real_" mi[mode] ".dat"); ++nreal; if (!(model in seen)) { seen[model] = 1; models = models " " model } }
    if (dev != "" && !(dev in devs)) { devs[dev] = 1; devlist = devlist (devlist == "" ? "" : " / ") dev }
    w = get("width"); hh = get("height")
    if (w != "" && hh != "") { sz = w "x" hh; if (!(sz in sizes)) { sizes[sz] = 1; szlist = szlist (szlist == "" ? "" : ", ") sz } }
  }
  END {
    if (bad) exit 1
    for (k = 0; k < nm; ++k) print order[k] > (dir "/modes.txt")
    print devlist > (dir "/device.txt")
    print szlist > (dir "/size.txt")
    printf "bench-plot: %d generated rows, %d real-model rows (%s), %d modes%s\n", ngen, nreal, (models == "" ? "none" : substr(models, 2)), nm, (skipped ? ", " skipped " rows skipped" : "") > "/dev/stderr"
    if (nm == 0) exit 1
  }
' "$csv" || { echo "bench-plot: nothing to plot in $csv" >&2; exit 1; }

for f in "$work"/gen_*.dat "$work"/real_*.dat; do
  [ -f "$f" ] && sort -g -k1,1 -o "$f" "$f"
done

# A gnuplot single-quoted string: only ' needs escaping (as '').
gq() { printf "'%s'" "${1//\'/\'\'}"; }
# Whether column COL of FILE has a value to plot.
has() { [ -s "$1" ] && awk -v c="$2" '$c != "NaN" { f = 1; exit } END { exit !f }' "$1"; }

mapfile -t modes <"$work/modes.txt"
device=$(cat "$work/device.txt")
sizes=$(cat "$work/size.txt")
color_for() {
  case $1 in
    surface) echo '#1f77b4' ;;
    wire) echo '#d62728' ;;
    wire+points) echo '#2ca02c' ;;
    *) local extra=('#9467bd' '#ff7f0e' '#8c564b' '#e377c2' '#17becf' '#7f7f7f' '#bcbd22')
       echo "${extra[$(($2 % ${#extra[@]}))]}" ;;
  esac
}

if echo 'set terminal pngcairo' | gnuplot >/dev/null 2>&1; then
  term="set terminal pngcairo size $size font 'sans,11' noenhanced"
  dlw=2
else  # the libgd png terminal draws no dashes: the "dashed" series are thin lines there
  term="set terminal png size $size font 'sans,11' noenhanced"
  dlw=1
fi

title="vkmorph bench"
[ -z "$device" ] || title+=" - $device"
[ -z "$sizes" ] || title+=" - $sizes"

# Panel (a): frame_ms (col 2) and pipelined_ms (col 3); panel (b): raster tri/s (col 5) and morph v/s (col 4).
pa=() pb=()
labelled=""
for i in "${!modes[@]}"; do
  m=${modes[$i]}
  c=$(color_for "$m" "$i")
  g=$work/gen_$i.dat r=$work/real_$i.dat
  has "$g" 2 && pa+=("$(gq "$g") using 1:2 with linespoints lc rgb '$c' dt 1 lw 2 pt 7 ps 0.7 title $(gq "$m  frame_ms")")
  has "$g" 3 && pa+=("$(gq "$g") using 1:3 with linespoints lc rgb '$c' dt 2 lw $dlw pt 6 ps 0.7 title $(gq "$m  pipelined_ms")")
  has "$r" 2 && pa+=("$(gq "$r") using 1:2 with points lc rgb '$c' pt 13 ps 1.6 notitle")
  has "$r" 3 && pa+=("$(gq "$r") using 1:3 with points lc rgb '$c' pt 12 ps 1.6 notitle")
  if [ -z "$labelled" ] && has "$r" 2; then  # name the real models once, next to their first mode's point
    pa+=("$(gq "$r") using 1:2:6 with labels left offset 1,-0.9 font ',9' tc rgb '#404040' notitle")
    labelled=1
  fi
  has "$g" 5 && pb+=("$(gq "$g") using 1:5 with linespoints lc rgb '$c' dt 1 lw 2 pt 7 ps 0.7 title $(gq "$m  raster_triangles_per_s")")
  has "$g" 4 && pb+=("$(gq "$g") using 1:4 with linespoints lc rgb '$c' dt 2 lw $dlw pt 6 ps 0.7 title $(gq "$m  morph_vertices_per_s")")
  has "$r" 5 && pb+=("$(gq "$r") using 1:5 with points lc rgb '$c' pt 13 ps 1.6 notitle")
  has "$r" 4 && pb+=("$(gq "$r") using 1:4 with points lc rgb '$c' pt 12 ps 1.6 notitle")
done
[ ${#pa[@]} -gt 0 ] || { echo "bench-plot: no frame_ms values to plot in $csv" >&2; exit 1; }
if [ -n "$labelled" ]; then  # one legend entry each for the real-model point styles
  pa+=("1/0 with points lc rgb '#404040' pt 13 ps 1.6 title 'real model: frame_ms'" "1/0 with points lc rgb '#404040' pt 12 ps 1.6 title 'real model: pipelined_ms'")
  [ ${#pb[@]} -eq 0 ] || pb+=("1/0 with points lc rgb '#404040' pt 13 ps 1.6 title 'real model: raster tri/s'" "1/0 with points lc rgb '#404040' pt 12 ps 1.6 title 'real model: morph v/s'")
fi
join_plot() { local IFS=$'\x1f'; local s="$*"; echo "plot ${s//$'\x1f'/, \\$'\n'     }"; }

{
  echo "$term"
  echo "set output $(gq "$png")"
  echo "set datafile missing 'NaN'"
  echo "set multiplot layout $([ ${#pb[@]} -gt 0 ] && echo 2 || echo 1),1 title $(gq "$title") font ',14'"
  echo "set logscale xy"
  echo "set grid xtics ytics mxtics mytics lc rgb '#dddddd'"
  echo "set format x '%.0s%c'"
  echo "set xlabel 'vertices'"
  echo "set key top left font ',9' spacing 0.9 box opaque"
  echo "set title 'Frame time (median): solid = frame_ms (morph + cull + raster + readback, GPU), dashed = pipelined_ms (pipelined PNG path)'"
  echo "set ylabel 'ms per frame'"
  echo "set format y '%g'"
  join_plot "${pa[@]}"
  if [ ${#pb[@]} -gt 0 ]; then
    echo "set title 'Throughput: solid = raster_triangles_per_s (over cull + raster), dashed = morph_vertices_per_s'"
    echo "set ylabel 'per second'"
    echo "set format y '%.0s%c'"
    join_plot "${pb[@]}"
  fi
  echo "unset multiplot"
} >"$work/plot.gp"

[ ${#pb[@]} -gt 0 ] || echo "bench-plot: no morph_vertices_per_s / raster_triangles_per_s values; throughput panel left out" >&2
gnuplot "$work/plot.gp" || { echo "bench-plot: gnuplot failed; script was:" >&2; cat -n "$work/plot.gp" >&2; exit 1; }
echo "bench-plot: wrote $png"
