#!/usr/bin/env bash
# The installed package, used by a project that is not vkmorph, three ways: find_package(vkmorph) against the
# static library, find_package(vkmorph) against a shared build (libvkmorph.so with a versioned SONAME, only the
# public API exported), and pkg-config. Each consumer renders the demo morph's middle frame; its bytes must equal
# `vkmorph render`'s for the same job. Where the build has the Python module, the installed one does the same.
#     check.sh SOURCE_DIR BUILD_DIR WORK_DIR [PYTHON]
set -euo pipefail
source=$1
build=$2
work=$3
python=${4:-python3}
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
export VKMORPH_VALIDATE=1

# The header is the one file installed under include/, and it includes nothing of the source tree.
check_headers() {
  local prefix=$1
  local headers
  headers=$(cd "$prefix/include" && find . -type f | sort)
  [ "$headers" = "./vkmorph/vkmorph.hpp" ] || { echo "installed headers: $headers" >&2; exit 1; }
  ! grep -n '#include "' "$prefix/include/vkmorph/vkmorph.hpp" || { echo "the header includes the source tree" >&2; exit 1; }
}

cmake --install "$build" --prefix "$work/static" >/dev/null
test -x "$work/static/bin/vkmorph"
check_headers "$work/static"
"$work/static/bin/vkmorph" render --t 0.5 --size 64x64 -o "$work/cli.png" -q

# Python: the installed package imports from the prefix alone (the extension carries the static library).
module=$(find "$work/static" -name '_vkmorph*.so' | head -1)
if [ -n "$module" ]; then
  package_dir=$(dirname "$(dirname "$module")")
  test -f "$package_dir/vkmorph/__init__.pyi"
  PYTHONPATH="$package_dir" "$python" -c "
import sys, vkmorph
engine = vkmorph.Engine(validation=True)
morph = vkmorph.Morph([vkmorph.Mesh.demoSphere(), vkmorph.Mesh.demoCube()])
frame = vkmorph.Renderer(engine, morph, vkmorph.RenderSettings(width=64, height=64)).render(0.5)
vkmorph.savePng(sys.argv[1], frame)
sys.exit(engine.validationMessages() != 0)" "$work/python.png"
  cmp "$work/cli.png" "$work/python.png"
  echo "package check: the installed Python module ($package_dir) rendered the CLI's bytes"
fi

# CMake, static.
cmake -S "$here/consumer" -B "$work/cmake-static" -DCMAKE_PREFIX_PATH="$work/static" >/dev/null
cmake --build "$work/cmake-static" >/dev/null
"$work/cmake-static/consumer" "$work/cmake-static.png"
cmp "$work/cli.png" "$work/cmake-static.png"

# pkg-config, static: `--libs` alone links.
export PKG_CONFIG_PATH="$work/static/lib/pkgconfig:$work/static/lib/x86_64-linux-gnu/pkgconfig"
# shellcheck disable=SC2046
g++ -std=c++20 "$here/consumer/main.cpp" -o "$work/pkg-consumer" $(pkg-config --cflags --libs vkmorph)
"$work/pkg-consumer" "$work/pkg-config.png"
cmp "$work/cli.png" "$work/pkg-config.png"

# CMake, shared: the library alone, built again with BUILD_SHARED_LIBS. Unoptimised and without debug information
# (-O0, no -g): what is checked is the library's shape (SONAME, exported symbols, a consumer linking it), and the
# optimiser is most of a build's time. The frame still equals the optimised CLI's byte for byte: the CPU side rounds
# the same either way (SSE2 arithmetic, no FMA contraction without -march), and the device renders it.
cmake -S "$source" -B "$work/shared-build" -DBUILD_SHARED_LIBS=ON -DVKMORPH_BUILD_TESTS=OFF \
  -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O0 -DCMAKE_C_FLAGS_DEBUG=-O0 >/dev/null
cmake --build "$work/shared-build" --target vkmorph vkmorph_cli -j "$(nproc)" >/dev/null
cmake --install "$work/shared-build" --prefix "$work/shared" >/dev/null
check_headers "$work/shared"
lib=$(find "$work/shared" -name 'libvkmorph.so.*.*.*' | head -1)
soname=$(objdump -p "$lib" | awk '/SONAME/ {print $2}')
case "$soname" in libvkmorph.so.[0-9]*) ;; *) echo "SONAME: '$soname'" >&2; exit 1 ;; esac
# Only the public API is exported: no internal class (gpu::Context, MorphRenderer, MeshData, ...).
if nm -DC --defined-only "$lib" | grep -E 'vkmorph::(gpu::|MorphRenderer|MorphPass|buildCorrespondence|MeshData::|loadObj)'; then
  echo "internal symbols are exported" >&2
  exit 1
fi
cmake -S "$here/consumer" -B "$work/cmake-shared" -DCMAKE_PREFIX_PATH="$work/shared" >/dev/null
cmake --build "$work/cmake-shared" >/dev/null
# (Not `ldd | grep -q`: under pipefail, grep leaving at the first match can make ldd die of SIGPIPE, failing the check.)
linked=$(ldd "$work/cmake-shared/consumer")
case "$linked" in *"$soname"*) ;; *) echo "the consumer does not link $soname: $linked" >&2; exit 1 ;; esac
"$work/cmake-shared/consumer" "$work/cmake-shared.png"
cmp "$work/cli.png" "$work/cmake-shared.png"
echo "package check: CMake static, CMake shared ($soname) and pkg-config consumers built, ran and matched the CLI's bytes"
