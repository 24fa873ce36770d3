#!/usr/bin/env bash
# Sweep throughput (issue 18): runs per hour of one scenario (default the 14 cm step, the full
# perceptive loop) through examples/pipelines/sweep.sh on this machine, REPEATS sweeps of SEEDS
# seeds with JOBS parallel runs each; prints each sweep's wall time, runs per hour and CPU
# seconds per run (user + system of everything the sweep ran), the median runs per hour, the
# record sizes, the machine and how loaded it was (uptime) before and after. Wall clock, so
# never a test: the README's performance section quotes what it printed.
#
#   tests/bench/loop/sweep_throughput.sh [BUILD_DIR] [SEEDS] [JOBS] [REPEATS] [SCENARIO]
#   defaults: build 4 2 3 examples/scenarios/step-14cm.yaml
set -euo pipefail
here=$(cd "$(dirname "$0")/../../.." && pwd)
build=$(cd "${1:-build}" && pwd)
seeds=${2:-4}
jobs=${3:-2}
repeats=${4:-3}
scenario=${5:-$here/examples/scenarios/step-14cm.yaml}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores"
echo "build: $build ($(git -C "$build/.." rev-parse --short HEAD 2> /dev/null || echo '?'))"
echo "load before: $(uptime)"
rates=()
for ((k = 1; k <= repeats; k++)); do
  start=$(date +%s.%N)
  # CPU seconds of the sweep and everything it ran (the fairer figure on a shared machine).
  /usr/bin/time -f '%U %S' -o "$work/cpu" \
    "$here/examples/pipelines/sweep.sh" --scenarios "$scenario" --seeds "$seeds" --jobs "$jobs" \
    --build "$build" --out "$work/sweep" 2> "$work/sweep.log" || {
    echo "sweep $k failed: $(tail -3 "$work/sweep.log")" >&2
    exit 1
  }
  end=$(date +%s.%N)
  cpu=$(awk '{ print $1 + $2 }' "$work/cpu")
  wall=$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')
  ok=$(jq -s '[.[] | select(.report != null and .report.success == true)] | length' \
    "$work/sweep/runs.jsonl")
  rate=$(awk -v n="$seeds" -v w="$wall" 'BEGIN { print n * 3600 / w }')
  rates+=("$rate")
  size=$(du -cb "$work"/sweep/runs/*.strd | tail -1 | cut -f1)
  printf 'sweep %d: %d runs (%d successes) in %.1f s: %.0f runs/hour; %.1f CPU s a run; records %.1f MB a run\n' \
    "$k" "$seeds" "$ok" "$wall" "$rate" "$(awk -v c="$cpu" -v n="$seeds" 'BEGIN { print c / n }')" \
    "$(awk -v s="$size" -v n="$seeds" 'BEGIN { print s / n / 1e6 }')"
  rm -rf "$work/sweep"
done
printf 'median: %.0f runs/hour (%d sweeps of %d runs, --jobs %d)\n' \
  "$(printf '%s\n' "${rates[@]}" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }')" \
  "$repeats" "$seeds" "$jobs"
echo "load after: $(uptime)"
