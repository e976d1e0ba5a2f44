#!/usr/bin/env bash
# Runs one fuzz target on its seed corpus (README.md):
#   run.sh [--fresh] <target> <fuzzer binary> <work dir> [libFuzzer options...]
# <target>: scene | manifest | exr | descriptors. The seeds are copied from the stored cases into
# <work dir>/seeds (afresh each run, so a run with a fixed -seed and -runs is repeatable);
# <work dir>/corpus keeps what the fuzzer finds and is the first corpus directory (kept between
# long runs; --fresh empties it first, as the short runs of the test command do). Crash inputs go
# to <work dir>/artifacts/.
set -euo pipefail

fresh=0
if [ "${1:-}" = --fresh ]; then
    fresh=1
    shift
fi
target=$1 binary=$2 work=$3
shift 3
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
here="$root/tools/fuzz"

# Per target: the seed files, a dictionary, and the memory limits (see docs/hardening.md).
options=()
case "$target" in
scene)
    seeds=("$root"/conformance/cases/*/scene.scene "$root"/conformance/scenes/*.scene)
    options+=(-dict="$here/scene.dict" -max_len=4096)
    ;;
manifest)
    seeds=("$root"/conformance/cases/*/case.manifest "$here"/findings/*.manifest)
    options+=(-dict="$here/manifest.dict" -max_len=4096)
    ;;
exr)
    # Six 5 × 3 images written by writeExr (Y, RGB, RGBA; half and float; ZIP), kept here, and the
    # smallest stored shadow map (128², a baked file): small images keep each input cheap.
    seeds=("$here"/seeds/exr/*.exr "$root"/conformance/cases/night_lamps/inputs/shadow0.exr)
    # OpenEXR allocates a header attribute's declared size (< 2 GiB) before reading it; the target
    # skips such inputs (exr_read_fuzzer.cpp), and these limits are the backstop for any other
    # allocation (docs/hardening.md, "Findings").
    options+=(-dict="$here/exr.dict" -max_len=4096 -malloc_limit_mb=2048 -rss_limit_mb=2560)
    ;;
descriptors)
    # The empty input is the valid default frame; the fuzzer grows its own corpus. The inputs of
    # the fixed findings are replayed first (regression inputs).
    seeds=("$here"/findings/*-descriptors-*)
    options+=(-max_len=1024)
    ;;
*)
    echo "run.sh: unknown target '$target' (scene, manifest, exr, descriptors)" >&2
    exit 2
    ;;
esac

rm -rf "$work/seeds"
[ $fresh -eq 1 ] && rm -rf "$work/corpus" "$work/artifacts"
mkdir -p "$work/seeds" "$work/corpus" "$work/artifacts"
i=0
for seed in "${seeds[@]}"; do
    cp "$seed" "$work/seeds/$i-$(basename "$seed")"
    i=$((i + 1))
done
# UBSan halts on the first report, so libFuzzer keeps the input as a crash.
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
exec "$binary" "${options[@]}" -artifact_prefix="$work/artifacts/" -print_final_stats=1 \
    "$@" "$work/corpus" "$work/seeds"
