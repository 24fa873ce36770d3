#!/usr/bin/env bash
# Runs one libFuzzer target for a bounded time (the fuzz.* tests, tests/fuzz/CMakeLists.txt):
#   run-fuzz.sh FUZZER SEEDS WORKDIR SECONDS [libFuzzer flags...]
# Seeds are read from SEEDS (committed, never written); new inputs go to WORKDIR/corpus, and a
# crash, leak, timeout or out-of-memory input to WORKDIR/crash-* etc. (add it to SEEDS once
# fixed). Prints one summary line (executions, corpus size, crashes), also kept in
# WORKDIR/summary.txt for .ci/run. Exit status: libFuzzer's (0 when nothing was found).
set -uo pipefail
fuzzer=$1 seeds=$2 work=$3 seconds=$4
shift 4
name=$(basename "$fuzzer")
mkdir -p "$work/corpus"
log=$work/log.txt
# -close_fd_mask=1: the tools' own output goes to /dev/null. Their one-line diagnostics stay
# in the log, next to the target's own message when it rejects an exit status.
# alloc_dealloc_mismatch=0: PCL (built as C++14) frees its point clouds with Eigen's aligned
# free, while this C++20 code allocates them with operator new (Eigen's class-specific
# operator new is off under C++17 aligned new); both are malloc/free underneath with glibc.
# Not fixed yet: see tests/fuzz/README.md.
export ASAN_OPTIONS=${ASAN_OPTIONS:-alloc_dealloc_mismatch=0}
"$fuzzer" -seed=1 -max_total_time="$seconds" -timeout=120 -rss_limit_mb=3072 -close_fd_mask=1 \
  -print_final_stats=1 -artifact_prefix="$work/" "$@" "$work/corpus" "$seeds" >"$log" 2>&1
status=$?
runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
corpus_files=$(find "$seeds" "$work/corpus" -type f | wc -l)
corpus_bytes=$(find "$seeds" "$work/corpus" -type f -printf '%s\n' | awk '{s += $1} END {print s + 0}')
found=$(find "$work" -maxdepth 1 \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' \
  -o -name 'oom-*' \) | wc -l)
coverage=$(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -1 | sed -E 's/^#[0-9]+[[:space:]]+DONE[[:space:]]+//')
summary="$name: ${runs:-0} executions in ${seconds} s, corpus $corpus_files inputs ($corpus_bytes bytes), $found crashes (status $status; $coverage)"
echo "$summary" | tee "$work/summary.txt"
if [ "$status" -ne 0 ]; then
  tail -n 60 "$log"
fi
exit "$status"
