#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine: installs what is missing, configures, builds and
# runs. Usage:
#   tools/tyndall.sh render [args for tyndall-render]   the main job (headless, writes images)
#   tools/tyndall.sh test                               builds and runs every test, and an engine's
#                                                       build against the installed package; then
#                                                       the CPU and Vulkan unit tests under ASan +
#                                                       UBSan and the fuzz targets' short runs
#                                                       (docs/hardening.md)
#   tools/tyndall.sh engine [args for the sample engine] the sample engine (sample_engine/):
#                                                       windowed when $DISPLAY is set (keys 1-4
#                                                       presets, L lamps, M medium, T pause),
#                                                       otherwise 240 frames headless into
#                                                       out/engine/ (*.exr, *.png)
#   tools/tyndall.sh build                              set-up and build only
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

packages=(cmake ninja-build g++ pkg-config libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers
          vulkan-tools glslang-tools spirv-tools libglm-dev libopenexr-dev python3-imath zlib1g-dev
          catch2 libglfw3-dev xvfb python3
          # The fuzz build: clang 15 and its libFuzzer (Debian 12's default clang is 14); llvm
          # gives the sanitizers' llvm-symbolizer (stack traces with names)
          clang-15 libfuzzer-15-dev llvm)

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

# Installs one build into a fresh prefix under build/package/ and builds and runs
# tools/package_consumer against it: an engine's build that sees only find_package(Tyndall).
# $1: the configure preset (its build directory is build/$1); $2: ON when the installation has the
# Vulkan backend. GLM is hidden from the consumer (the core's use of it must not leak), and Vulkan
# too for a core-only installation.
check_installed_package() {
    local preset=$1 vulkan=$2
    local prefix="build/package/$preset/install" consumer="build/package/$preset/consumer"
    rm -rf "build/package/$preset"
    cmake --install "build/$preset" --prefix "$prefix" >/dev/null
    local hidden=(-DCMAKE_DISABLE_FIND_PACKAGE_glm=ON)
    [ "$vulkan" = ON ] || hidden+=(-DCMAKE_DISABLE_FIND_PACKAGE_Vulkan=ON)
    cmake -S tools/package_consumer -B "$consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
          -DCMAKE_PREFIX_PATH="$root/$prefix" -DTYNDALL_CONSUMER_VULKAN="$vulkan" \
          --no-warn-unused-cli "${hidden[@]}" >/dev/null
    cmake --build "$consumer"
    "$consumer/tyndall_package_consumer"
}

case "${1:-}" in
render)
    shift
    build
    mkdir -p out
    # The sunset town (a sun through buildings and a tree), then a lamp behind a fence in fog
    # (an omni light with a cube shadow map and a spot): every light type the GPU path renders.
    ./build/release/tools/tyndall-render --scene conformance/scenes/default.scene --out out/default "$@"
    ./build/release/tools/tyndall-render --scene conformance/scenes/lamp_fence.scene \
        --out out/lamp_fence "$@"
    ;;
test)
    build
    check_installed_package release ON
    # The core must build and pass its tests with no graphics API in sight: a separate
    # configuration that does not look for Vulkan at all.
    cmake --preset core-only >/dev/null
    cmake --build --preset core-only -j"$(nproc)"
    ctest --preset core-only
    check_installed_package core-only OFF
    ctest --preset release
    # Sanitizers: the CPU tests and the Vulkan unit tests, built with ASan + UBSan and run under
    # the debug test preset's options (LeakSanitizer with the driver's suppressions, UBSan
    # halting); the conformance subset, bench and soak stay in the release run above.
    cmake --preset debug >/dev/null
    cmake --build --preset debug -j"$(nproc)"
    ctest --preset debug -j"$(nproc)"
    # Fuzzing: each target's short deterministic run from its seed corpus (clang, libFuzzer).
    cmake --preset fuzz >/dev/null
    cmake --build --preset fuzz -j"$(nproc)"
    ctest --preset fuzz
    ;;
engine)
    shift
    install_missing
    cmake --preset release >/dev/null
    cmake --build --preset release -j"$(nproc)" --target tyndall-sample-engine
    if [ -n "${DISPLAY:-}" ]; then
        ./build/release/sample_engine/tyndall-sample-engine "$@"
    else
        mkdir -p out/engine
        ./build/release/sample_engine/tyndall-sample-engine --headless --frames 240 \
            --out out/engine "$@"
    fi
    ;;
build)
    build
    ;;
*)
    echo "usage: tools/tyndall.sh render|test|engine|build" >&2
    exit 2
    ;;
esac
