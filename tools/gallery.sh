#!/usr/bin/env bash
# Renders the README's gallery: one contact sheet of the demo morph per mode and shading, into data/gallery/,
# and the README's picture, data/demo-morph.png.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
vkmorph=${VKMORPH:-${BUILD_DIR:-$root/build}/vkmorph}
out=$root/data/gallery
mkdir -p "$out"
sheet() { # name, options...
  local name=$1; shift
  "$vkmorph" render -q -n 6 -s 192x192 --out '' --sheet "$out/$name.png" --sheet-columns 6 "$@"
}
sheet surface-gouraud --mode surface
sheet surface-flat --mode surface --shading flat
sheet surface-phong --mode surface --shading phong
sheet wire --mode wire
sheet points --mode points --vertex-size 3
sheet surface+wire --mode surface+wire --msaa 4
sheet wire+points --mode wire+points --vertex-size 3
sheet hidden-line --mode hidden-line --msaa 4
sheet dotted --mode surface+wire --edge-style dotted --edge-width 2 --msaa 4
sheet perspective-orbit --projection perspective --orbit 90 --mode surface+wire --msaa 4
# The README's picture: the demo at t = 0, 0.25, 0.5, 0.75, 1.
"$vkmorph" render -q -n 5 -s 192x192 --out '' --sheet "$root/data/demo-morph.png" --sheet-columns 5
echo "gallery: $(ls "$out" | wc -l) sheets in $out"
