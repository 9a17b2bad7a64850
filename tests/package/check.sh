#!/usr/bin/env bash
# Installs the built vkmorph into a temporary prefix, then builds and runs a separate project against it, once
# with find_package(vkmorph) and once with pkg-config.   check.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
test -x "$work/prefix/bin/vkmorph"
test -f "$work/prefix/include/vkmorph/vkmorph/vkmorph.hpp"

cmake -S "$here/consumer" -B "$work/cmake-build" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/cmake-build" >/dev/null
VKMORPH_VALIDATE=1 "$work/cmake-build/consumer"

export PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig:$work/prefix/lib/x86_64-linux-gnu/pkgconfig"
g++ -std=c++20 "$here/consumer/main.cpp" -o "$work/pkg-consumer" $(pkg-config --cflags vkmorph) \
    $(pkg-config --libs --static vkmorph)
VKMORPH_VALIDATE=1 "$work/pkg-consumer"
echo "package check: find_package and pkg-config consumers both built and ran"
