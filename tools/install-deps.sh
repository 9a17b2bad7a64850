#!/usr/bin/env bash
# Installs the Debian 12 packages vkmorph needs (as root, or through sudo); does nothing when they are there.
#
#   install-deps.sh           to build and run the vkmorph tool and the library (what tools/demo.sh needs)
#   install-deps.sh --test    also what the test suite needs: the validation layers, Catch2, ffmpeg, the Python
#                             module's build and tests (-DVKMORPH_PYTHON=ON: pybind11, numpy, pytest), Pillow
#                             and Chromium (they decode the animations and open the report page); and, where
#                             node and npm are installed, the Khronos glTF Validator from npm (gltf-validator)
#   install-deps.sh --fuzz    also clang and its libFuzzer (tools/fuzz.sh)
set -euo pipefail

packages=(
  cmake g++ make pkg-config ccache
  libvulkan-dev mesa-vulkan-drivers glslang-tools
  libglm-dev libtinyobjloader-dev libtinygltf-dev libcli11-dev nlohmann-json3-dev libspng-dev libmeshoptimizer-dev libeigen3-dev
  libwebp-dev libgif-dev
)
case "${1:-}" in
  "") ;;
  --test) packages+=(vulkan-validationlayers catch2 ffmpeg python3-dev pybind11-dev python3-numpy python3-pytest
                    python3-pil chromium) ;;
  --fuzz) packages+=(clang libclang-rt-14-dev) ;;
  *) echo "usage: install-deps.sh [--test|--fuzz]" >&2; exit 2 ;;
esac

# The glTF Validator is not a Debian package: npm, into the global modules, where node and npm are.
install_gltf_validator() {
  [ "${1:-}" = --test ] && command -v node >/dev/null && command -v npm >/dev/null || return 0
  NODE_PATH=$(npm root -g) node -e "require('gltf-validator')" 2>/dev/null && return 0
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  echo "install-deps: installing gltf-validator (npm)" >&2
  $sudo npm install -g --silent gltf-validator >/dev/null || echo "install-deps: gltf-validator not installed" >&2
}

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then install_gltf_validator "${1:-}"; exit 0; fi

sudo=""
[ "$(id -u)" -eq 0 ] || sudo=sudo
echo "install-deps: installing ${missing[*]}" >&2
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
install_gltf_validator "${1:-}"
