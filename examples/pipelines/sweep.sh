#!/usr/bin/env bash
# Sweeps: every scenario x seed x parameter set runs as
#   simulate --scenario S --seed N --controller 'CONTROLLER' --record RUN.strd
#   frames --json report --scenario S RUN.strd
# in parallel with GNU parallel (local jobs by default, other hosts with --sshloginfile), and
# the report lines are gathered into one CSV (jq), one row per run.
#
# Usage: sweep.sh [options]
#   --scenarios 'A.yaml B.yaml'  scenario files (default: examples/scenarios/step-14cm.yaml)
#   --seeds N                    seeds 1..N (default 10), or --seed-list '3 7 11'
#   --runs FILE                  instead of --scenarios and seeds: the runs, one per line,
#                                SCENARIO<TAB>SEED (a scenario per seed, e.g. the terrain
#                                suite's; lines starting with # are comments)
#   --params FILE                parameter sets, one per line: NAME<TAB>CONTROLLER (lines
#                                starting with # are comments); default one set "default"
#                                with the full loop 'map-fuse | map-score | footholds |
#                                com-plan | wbc-step'
#   --controller CMD             one set "default" with this controller instead
#   --hold                       no controller: simulate --hold (a stand-in that stands still,
#                                for testing the sweep itself; the set names are kept)
#   --duration T                 simulated seconds (default: the scenario's)
#   --timing                     record compute times; the CSV gets rtf
#   --jobs N                     parallel jobs per host (default: the cores, parallel's -j)
#   --sshloginfile FILE          passed to parallel: run on these hosts too (they need the same
#                                paths: a shared file system or the same checkout and build)
#   --build DIR                  a build directory: DIR/tools is put first in PATH
#   --out DIR                    records, reports and the CSV (default: sweep-out)
#   --dry-run                    print the runs (TSV) and exit
# Output: DIR/sweep.csv; DIR/runs/<scenario>-s<seed>-<set>.{strd,json,log}.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
self=$(cd "$(dirname "$0")" && pwd)/$(basename "$0")
full_loop='map-fuse | map-score | footholds | com-plan | wbc-step'

# --- one run (what parallel calls): --run-one OUT SCENARIO SEED SET CONTROLLER --------------
if [ "${1:-}" = "--run-one" ]; then
  shift
  out=$1 scenario=$2 seed=$3 set=$4 controller=$5
  : "${SWEEP_DURATION:=}" "${SWEEP_TIMING:=}" "${SWEEP_HOLD:=}"
  name="$(basename "$scenario" .yaml)-s$seed-$set"
  rec="$out/runs/$name.strd"
  args=(--scenario "$scenario" --seed "$seed" --record "$rec")
  [ -n "$SWEEP_DURATION" ] && args+=(--duration "$SWEEP_DURATION")
  if [ -n "$SWEEP_HOLD" ]; then args+=(--hold); else args+=(--controller "$controller"); fi
  timing=()
  [ -n "$SWEEP_TIMING" ] && timing=(--timing)
  status=0
  simulate "${timing[@]}" "${args[@]}" > /dev/null 2> "$out/runs/$name.log" || status=$?
  # simulate: 0 completed, 1 fell or missed the goal; both are results to report.
  report=null
  if [ -s "$rec" ] && frames --json "${timing[@]}" report --scenario "$scenario" "$rec" \
       > "$out/runs/$name.json" 2>> "$out/runs/$name.log"; then
    report=$(cat "$out/runs/$name.json")
  fi
  jq -cn --arg file "$scenario" --argjson seed "$seed" --arg set "$set" \
         --argjson exit "$status" --argjson report "$report" \
         '{scenario_file: $file, seed: $seed, params: $set, exit: $exit, report: $report}'
  exit 0
fi

scenarios="$here/scenarios/step-14cm.yaml"
seeds=""
nseeds=10
runs=""
params=""
controller=""
jobs=()
ssh=()
out=sweep-out
dry=""
export SWEEP_DURATION="" SWEEP_TIMING="" SWEEP_HOLD=""
while [ $# -gt 0 ]; do
  case $1 in
    --scenarios) scenarios=$2; shift 2 ;;
    --seeds) nseeds=$2; shift 2 ;;
    --seed-list) seeds=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --params) params=$2; shift 2 ;;
    --controller) controller=$2; shift 2 ;;
    --hold) SWEEP_HOLD=1; shift ;;
    --duration) SWEEP_DURATION=$2; shift 2 ;;
    --timing) SWEEP_TIMING=1; shift ;;
    --jobs) jobs=(-j "$2"); shift 2 ;;
    --sshloginfile) ssh=(--sshloginfile "$2"); shift 2 ;;
    --build) PATH="$(cd "$2" && pwd)/tools:$PATH"; export PATH; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --dry-run) dry=1; shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "sweep.sh: unknown option $1 (see --help)" >&2; exit 64 ;;
  esac
done
[ -n "$seeds" ] || seeds=$(seq 1 "$nseeds")
for tool in simulate frames jq parallel; do
  command -v "$tool" > /dev/null || { echo "sweep.sh: $tool not found in PATH" >&2; exit 69; }
done

# The parameter sets: NAME<TAB>CONTROLLER lines.
sets=$(mktemp)
trap 'rm -f "$sets"' EXIT
if [ -n "$params" ]; then
  grep -v '^[[:space:]]*\(#\|$\)' "$params" > "$sets"
else
  printf 'default\t%s\n' "${controller:-$full_loop}" > "$sets"
fi
if awk -F '\t' 'NF < 2 || $1 !~ /^[A-Za-z0-9_.-]+$/ { bad = 1 } END { exit !bad }' "$sets"; then
  echo "sweep.sh: $params: each line must be NAME<TAB>CONTROLLER, NAME of [A-Za-z0-9_.-]" >&2
  exit 64
fi

# The runs: scenario, seed, set, controller.
mkdir -p "$out/runs"
out=$(cd "$out" && pwd)
jobs_file="$out/runs.tsv"
: > "$jobs_file"
pairs=$(mktemp)
trap 'rm -f "$sets" "$pairs"' EXIT
if [ -n "$runs" ]; then
  [ -r "$runs" ] || { echo "sweep.sh: cannot read $runs" >&2; exit 66; }
  grep -v '^[[:space:]]*\(#\|$\)' "$runs" > "$pairs" || true
  if awk -F '\t' 'NF != 2 || $2 !~ /^[0-9]+$/ { bad = 1 } END { exit !bad }' "$pairs"; then
    echo "sweep.sh: $runs: each line must be SCENARIO<TAB>SEED" >&2
    exit 64
  fi
else
  for s in $scenarios; do
    for n in $seeds; do printf '%s\t%s\n' "$s" "$n" >> "$pairs"; done
  done
fi
while IFS=$'\t' read -r s n; do
  [ -r "$s" ] || { echo "sweep.sh: cannot read scenario $s" >&2; exit 66; }
  s=$(cd "$(dirname "$s")" && pwd)/$(basename "$s")
  while IFS=$'\t' read -r name cmd; do
    printf '%s\t%s\t%s\t%s\n' "$s" "$n" "$name" "$cmd" >> "$jobs_file"
  done < "$sets"
done < "$pairs"
if [ -n "$dry" ]; then
  cat "$jobs_file"
  exit 0
fi

# parallel runs each line as: sweep.sh --run-one OUT S N SET CONTROLLER; --env passes the
# settings to ssh hosts. --keep-order keeps the CSV in the order of runs.tsv.
parallel --will-cite --colsep '\t' --keep-order --halt never "${jobs[@]}" "${ssh[@]}" \
  --env PATH --env SWEEP_DURATION --env SWEEP_TIMING --env SWEEP_HOLD \
  "$self" --run-one "$out" {1} {2} {3} {4} :::: "$jobs_file" > "$out/runs.jsonl"

jq -rs '
  ["scenario_file", "seed", "params", "exit", "scenario", "success", "fell", "sim_time",
   "distance", "vel_rms", "zmp_margin_min", "cop_margin_min", "hip_foot_min", "hip_foot_max",
   "hip_foot_violations", "slip_max", "rtf"] as $cols
  | ($cols | @csv),
    (.[] | . as $r | ($r.report // {}) as $p
     | [$r.scenario_file, $r.seed, $r.params, $r.exit]
       + ($cols[4:] | map($p[.])) | @csv)
' "$out/runs.jsonl" > "$out/sweep.csv"
echo "sweep.sh: $(($(wc -l < "$out/sweep.csv") - 1)) runs in $out/sweep.csv" >&2
