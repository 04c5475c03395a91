#!/usr/bin/env bash
# Instructions and (simulated) mispredicted branches per frame of `shadelab bench`, on one
# thread under valgrind's cachegrind: deterministic, so a change of a few per cent shows on a
# host whose frame times swing by 2× from minute to minute. The set-up (mesh loading, the
# warm-up frames) is taken out by running 1 and 6 timed frames and dividing the difference
# by 5. The branch counts come from cachegrind's simple predictor, not the processor's: read
# them as a direction, not a figure.
#
# Usage: benches/instructions-per-frame.sh [SHADELAB_BINARY] -- BENCH_ARGUMENTS...
#   benches/instructions-per-frame.sh target/release/shadelab -- --mesh tests/meshes/stanford-bunny.obj --model flat
# Needs valgrind (Debian: apt-get install valgrind).
set -euo pipefail
binary=target/release/shadelab
if [ "${1:-}" != "--" ] && [ $# -gt 0 ]; then binary=$1; shift; fi
[ "${1:-}" = "--" ] && shift
command -v valgrind >/dev/null || { echo "valgrind is missing (apt-get install valgrind)" >&2; exit 2; }
count() {
    local log
    log=$(mktemp)
    if ! RAYON_NUM_THREADS=1 valgrind --tool=cachegrind --cache-sim=no --branch-sim=yes \
        --cachegrind-out-file=/dev/null "$binary" bench "$@" >/dev/null 2>"$log"; then
        echo "shadelab bench $* failed:" >&2
        grep -v '^==' "$log" >&2 || true
        rm -f "$log"
        exit 2
    fi
    awk '/I *refs:/ {gsub(",", "", $4); i = $4} /Mispredicts:/ {gsub(",", "", $3); m = $3} END {print i, m}' "$log"
    rm -f "$log"
}
first=$(count "$@" --frames 1)
sixth=$(count "$@" --frames 6)
read -r i1 m1 <<<"$first"
read -r i6 m6 <<<"$sixth"
awk -v i="$((i6 - i1))" -v m="$((m6 - m1))" \
    'BEGIN {printf "instructions per frame %.2f M, mispredicted branches per frame %.3f M\n", i / 5e6, m / 5e6}'
