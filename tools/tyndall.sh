#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine: installs what is missing, configures, builds and
# runs. Usage:
#   tools/tyndall.sh render [args for tyndall-render]   the main job (headless, writes images)
#   tools/tyndall.sh test                               builds and runs every test
#   tools/tyndall.sh build                              set-up and build only
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

packages=(cmake ninja-build g++ pkg-config libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers
          vulkan-tools glslang-tools spirv-tools libglm-dev libopenexr-dev python3-imath zlib1g-dev
          catch2 libglfw3-dev xvfb python3)

install_missing() {
    local missing=()
    for p in "${packages[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    echo "Installing: ${missing[*]}"
    local sudo=""
    [ "$(id -u)" -ne 0 ] && sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

build() {
    install_missing
    cmake --preset release >/dev/null
    cmake --build --preset release -j"$(nproc)"
}

case "${1:-}" in
render)
    shift
    build
    mkdir -p out
    ./build/release/tools/tyndall-render --scene conformance/scenes/default.scene --out out/default "$@"
    ;;
test)
    build
    # The core must build and pass its tests with no graphics API in sight: a separate
    # configuration that does not look for Vulkan at all.
    cmake --preset core-only >/dev/null
    cmake --build --preset core-only -j"$(nproc)"
    ctest --preset core-only
    ctest --preset release
    ;;
build)
    build
    ;;
*)
    echo "usage: tools/tyndall.sh render|test|build" >&2
    exit 2
    ;;
esac
