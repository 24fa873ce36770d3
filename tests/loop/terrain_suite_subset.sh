#!/usr/bin/env bash
# The terrain suite's CI subset: a few cells, one seed, through examples/pipelines/
# terrain-suite.sh (the generator, sweep.sh, GNU parallel, the tables), checked on the reports:
# one report per cell, each a success without a fall and without hip-to-foot violations, with
# MotionPlans; with --require-zmp also without ZMP violations of the accepted plans (off until
# com-plan's line supports keep the ZMP within 1 cm: on today's main 40-60 % of the plans of
# every trot leave it, issue 15). Never on time.
#   terrain_suite_subset.sh [--require-zmp] TOOLS_DIR OUT_DIR 'family:difficulty ...'
set -euo pipefail
require_zmp=false
if [ "${1:-}" = --require-zmp ]; then require_zmp=true; shift; fi
tools=$1 out=$2 cells=$3
here=$(cd "$(dirname "$0")/../.." && pwd)
PATH="$tools:$PATH"
rm -rf "$out"
"$here/examples/pipelines/terrain-suite.sh" --cells "$cells" --seed-list 1 --jobs 1 --out "$out"
n=$(echo $cells | wc -w)
cat "$out/success.md"
jq -se --argjson n "$n" --argjson zmp "$require_zmp" '
  length == $n and all(.[]; .report != null and .report.success == true and
    .report.fell == false and .report.hip_foot_violations == 0 and
    .report.motion_plans > 0 and (($zmp | not) or .report.zmp_violations == 0))
' "$out/runs.jsonl" > /dev/null || {
  echo "terrain suite subset: expected $n clean runs (zmp_violations 0: $require_zmp):" >&2
  jq -c '{scenario_file, report: (.report // {} | {success, fell, fell_time, fell_reason,
          hip_foot_violations, zmp_violations, motion_plans, distance})}' "$out/runs.jsonl" >&2
  exit 1
}
[ -s "$out/heatmap.png" ] && [ "$(wc -l < "$out/suite.csv")" -eq $((n + 1)) ]
