#!/usr/bin/env bash
# The long fuzz runs (docs/hardening.md records them): each named target (all four by default),
# in one process until RUNS inputs (default 10 million) or SECONDS_LIMIT seconds (default: none),
# whichever comes first, at low priority; then the corpus it grew is replayed once under
# AddressSanitizer.
#
# Two builds, because one input per core-second matters here: the run uses BUILD (default
# `fuzz-long`: UBSan and libFuzzer's coverage, no ASan, 8-15x the inputs per second of the ASan
# build on the parsers), and REPLAY (default `fuzz`: ASan + UBSan) then executes every input of
# the corpus and the seeds, so each input that reached new coverage also runs under ASan. Without
# ASan a memory error the run meets shows only if it crashes; -malloc_limit_mb needs ASan's
# allocator, -rss_limit_mb does not (run.sh sets both).
#
# A finding stops that process (its input lands in build/fuzz/long/<target>/artifacts/); FORK=N
# runs libFuzzer's fork mode instead, N workers that go on past findings (slower per input: each
# job restarts the process). The corpus in build/fuzz/long/<target>/corpus is kept, so a next run
# resumes. The fuzzer binary is copied first, so that a rebuild during the run does not change what
# it runs.
#   cmake --preset fuzz-long && cmake --build --preset fuzz-long
#   cmake --preset fuzz && cmake --build --preset fuzz
#   tools/fuzz/long_run.sh [scene manifest exr descriptors]
# The last lines of each log (build/fuzz/long/<target>.log) give the executions, exec/s, coverage
# and corpus; build/fuzz/long/<target>.replay.log the replay's.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
runs=${RUNS:-10000000}
build=${BUILD:-fuzz-long}
replay=${REPLAY:-fuzz}
mode=()
[ -n "${FORK:-}" ] && mode=(-fork="$FORK" -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1)
limit=()
[ -n "${SECONDS_LIMIT:-}" ] && limit=(-max_total_time="$SECONDS_LIMIT")
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(scene manifest exr descriptors)
mkdir -p "$root/build/fuzz/long"
for target in "${targets[@]}"; do
    log="$root/build/fuzz/long/$target.log"
    work="$root/build/fuzz/long/$target"
    echo "fuzz $target: $runs inputs ($build build), log $log"
    start=$(date +%s)
    binary="$root/build/fuzz/long/tyndall-fuzz-$target"
    cp "$root/build/$build/tools/fuzz/tyndall-fuzz-$target" "$binary"
    nice -n 19 "$root/tools/fuzz/run.sh" "$target" "$binary" "$work" -seed=1 "${mode[@]}" \
        -runs="$runs" "${limit[@]}" >"$log" 2>&1 || true
    echo "fuzz $target: done in $(( $(date +%s) - start )) s; findings: $(ls "$work/artifacts" | wc -l)"
    tail -n 3 "$log"
    replayer="$root/build/$replay/tools/fuzz/tyndall-fuzz-$target"
    if [ -x "$replayer" ]; then
        # -runs=0: load (execute) every input of the corpus and the seeds, fuzz nothing.
        status=passed
        nice -n 19 "$root/tools/fuzz/run.sh" "$target" "$replayer" "$work" -runs=0 \
            >"$work.replay.log" 2>&1 || status=FAILED
        echo "replay $target under $replay ($(ls "$work/corpus" | wc -l) corpus inputs): $status," \
             "log $work.replay.log"
    else
        echo "replay $target: no $replayer (build the $replay preset)"
    fi
done
