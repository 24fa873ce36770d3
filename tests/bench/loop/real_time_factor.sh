#!/usr/bin/env bash
# The closed loop's real-time factor (issue 9): simulated seconds per wall-clock second of
#   simulate --timing --scenario S --controller 'map-fuse --timing | map-score --timing |
#     footholds --timing | com-plan --timing | wbc-step --timing' --record RUN.strd
# over R runs (wall clock of the whole loop, pipes and scheduling included), then the median,
# and each stage's compute time from the last run's `frames report --timing --json` (median
# and max per tick, and median x ticks as its typical share). map-fuse is absent from the
# stages: map-score consumes its ElevationMap frame, so its time never reaches the record.
# Timing, so never a test: see the README's performance section for the measured numbers.
#
#   tests/bench/loop/real_time_factor.sh [BUILD_DIR] [SCENARIO] [RUNS]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build}
scenario=${2:-$here/../../../examples/scenarios/step-14cm.yaml}
runs=${3:-3}
export PATH="$build/tools:$PATH"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
controller='map-fuse --timing | map-score --timing | footholds --timing | com-plan --timing | wbc-step --timing'

rtfs=()
for ((k = 1; k <= runs; k++)); do
  start=$(date +%s.%N)
  simulate --timing --scenario "$scenario" --controller "$controller" \
    --record "$work/run.strd" > /dev/null 2> "$work/run.log" || {
    echo "run $k failed: $(tail -1 "$work/run.log")" >&2
    exit 1
  }
  end=$(date +%s.%N)
  frames --json report --timing "$work/run.strd" > "$work/report.json"
  sim_time=$(jq -r .sim_time "$work/report.json")
  wall=$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')
  rtf=$(awk -v s="$sim_time" -v w="$wall" 'BEGIN { print s / w }')
  rtfs+=("$rtf")
  printf 'run %d: %.1f s simulated in %.2f s: %.2fx real time\n' "$k" "$sim_time" "$wall" "$rtf"
done
printf 'median: %.2fx real time over %d runs (target >= 1, stretch >= 3)\n' \
  "$(printf '%s\n' "${rtfs[@]}" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }')" "$runs"
echo "per stage, last run (ms per tick; median x ticks in s):"
jq -r '.stage_ms | to_entries[] | [.key, .value.median, .value.max, .value.ticks, .value.median * .value.ticks / 1000] | @tsv' \
  "$work/report.json" | awk -F'\t' '{ printf "  %-10s median %7.3f  max %7.2f  ticks %5d  ~%5.2f s\n", $1, $2, $3, $4, $5 }'
