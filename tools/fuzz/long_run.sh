#!/usr/bin/env bash
# The long fuzz runs (docs/hardening.md records them): each named target (all four by default),
# in one process until RUNS inputs (default 10 million) or SECONDS_LIMIT seconds (default: none),
# whichever comes first, at low priority. A finding stops that process (its input lands in
# build/fuzz/long/<target>/artifacts/); FORK=N runs libFuzzer's fork mode instead, N workers that
# go on past findings (slower per input: each job restarts the process). The corpus in build/fuzz/long/<target>/corpus is kept, so a next run resumes. The
# fuzzer binary is copied first, so that a rebuild during the run does not change what it runs.
#   cmake --preset fuzz && cmake --build --preset fuzz
#   tools/fuzz/long_run.sh [scene manifest exr descriptors]
# The last lines of each log (build/fuzz/long/<target>.log) give the executions, exec/s,
# coverage and corpus.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
runs=${RUNS:-10000000}
mode=()
[ -n "${FORK:-}" ] && mode=(-fork="$FORK" -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1)
limit=()
[ -n "${SECONDS_LIMIT:-}" ] && limit=(-max_total_time="$SECONDS_LIMIT")
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(scene manifest exr descriptors)
mkdir -p "$root/build/fuzz/long"
for target in "${targets[@]}"; do
    log="$root/build/fuzz/long/$target.log"
    echo "fuzz $target: $runs inputs, log $log"
    start=$(date +%s)
    binary="$root/build/fuzz/long/tyndall-fuzz-$target"
    cp "$root/build/fuzz/tools/fuzz/tyndall-fuzz-$target" "$binary"
    nice -n 19 "$root/tools/fuzz/run.sh" "$target" "$binary" \
        "$root/build/fuzz/long/$target" -seed=1 "${mode[@]}" -runs="$runs" "${limit[@]}" \
        >"$log" 2>&1 || true
    echo "fuzz $target: done in $(( $(date +%s) - start )) s; findings: $(ls "$root/build/fuzz/long/$target/artifacts" | wc -l)"
    tail -n 3 "$log"
done
