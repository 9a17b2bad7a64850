#!/usr/bin/env bash
# Installs the Debian 12 packages vkmorph needs to build, run and test (as root, or through sudo).
# Does nothing when they are all installed already. With --fuzz, also clang and its libFuzzer (tools/fuzz.sh).
set -euo pipefail

packages=(
  cmake g++ make pkg-config ccache
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslang-tools
  libglm-dev libtinyobjloader-dev libcli11-dev nlohmann-json3-dev libspng-dev libmeshoptimizer-dev catch2
  ffmpeg
)
[ "${1:-}" != "--fuzz" ] || packages+=(clang libclang-rt-14-dev)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
[ "$(id -u)" -eq 0 ] || sudo=sudo
echo "install-deps: installing ${missing[*]}" >&2
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
