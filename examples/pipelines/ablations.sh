#!/usr/bin/env bash
# The thesis' ablations as parameter sets of sweep.sh, on the same scenarios and seeds, into
# one CSV (column params names the set):
#   full           map-fuse | map-score | footholds | com-plan | wbc-step
#   no-terrain     footholds --no-terrain        (footholds without perception, chapter 3)
#   torso          com-plan --mode torso         (torso control instead of the optimization, 4.1)
#   no-kinematic   com-plan --kinematic none     (without the constraints of Eq. 4.22, section 4.3)
#   plane-normal   wbc-step --friction-normal plane (friction cones on the plane normal, ch. 5)
# Every other option goes to sweep.sh (--scenarios, --seeds, --seed-list, --duration, --jobs,
# --sshloginfile, --build, --hold, --dry-run, --timing); --out defaults to ablations-out.
# On the terrain suite's cells instead of scenario files (terrain-suite.sh):
#   --suite                 the cells of issue 15: the 20 cm step up and down, 17 cm stairs
#                           up, the 15 cm gap and the 20 degree incline up
#   --suite-cells 'f:d ...' these cells (make_suite.py --list names them)
# then the other options go to terrain-suite.sh (--seeds, --seed-list, --jobs, --build, --hold,
# --duration, --sshloginfile, --dry-run), and DIR/ablations.md gets one row per cell and one
# column per set: clean runs / runs (successes), and the difference of clean runs to "full".
# Usage: ablations.sh [sweep.sh options] | ablations.sh --suite [terrain-suite.sh options]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "${TMPDIR:-/tmp}"
params=$(mktemp)
trap 'rm -f "$params"' EXIT
map='map-fuse | map-score'
cat > "$params" <<SETS
full	$map | footholds | com-plan | wbc-step
no-terrain	$map | footholds --no-terrain | com-plan | wbc-step
torso	$map | footholds | com-plan --mode torso | wbc-step
no-kinematic	$map | footholds | com-plan --kinematic none | wbc-step
plane-normal	$map | footholds | com-plan | wbc-step --friction-normal plane
SETS
out=ablations-out
args=()
cells=""
while [ $# -gt 0 ]; do
  case $1 in
    --out) out=$2; shift 2 ;;
    --suite) cells="step-up-down:20cm stairs-up:17cm gap:15cm incline-up:20deg"; shift ;;
    --suite-cells) cells=$2; shift 2 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    --params|--controller) echo "ablations.sh: $1: the sets are the ablations" >&2; exit 64 ;;
    *) args+=("$1"); shift ;;
  esac
done
if [ -z "$cells" ]; then
  "$here/sweep.sh" --params "$params" --out "$out" "${args[@]}"
  exit 0
fi
status=0
"$here/terrain-suite.sh" --cells "$cells" --params "$params" --out "$out" "${args[@]}" ||
  status=$?
[ -s "$out/runs.jsonl" ] || exit "$status"
case " ${args[*]} " in *" --dry-run "*) exit "$status" ;; esac
# The ablation table: cells (cells.tsv order) x sets (params file order).
jq -rs --rawfile cells "$out/cells.tsv" --arg sets "$(cut -f 1 "$params" | tr '\n' ' ')" '
  ($cells | split("\n") | .[1:] | map(select(length > 0) | split("\t"))) as $rows
  | ($rows | map({key: .[0], value: "\(.[1]) \(.[2])"}) | from_entries) as $cell
  | ($rows | reduce .[] as $x ([]; ("\($x[1]) \($x[2])") as $c
        | if index([$c]) then . else . + [$c] end)) as $order
  | ($sets | split(" ") | map(select(length > 0))) as $sets
  | group_by($cell[.scenario_file]) | map({key: $cell[.[0].scenario_file], value: .})
  | from_entries as $by
  | "| cell | " + ($sets | join(" | ")) + " |",
    "|---|" + ($sets | map("---") | join("|")) + "|",
    ($order[] as $c | ($by[$c] // []) as $runs
     | ($sets | map(. as $s | $runs | map(select(.params == $s))
         | {n: length,
            clean: map(select(.report.success == true and .report.hip_foot_violations == 0))
                   | length,
            ok: map(select(.report.success == true)) | length})) as $r
     | "| \($c) | " + ([range(0; $sets | length) as $i | $r[$i]
         | "\(.clean)/\(.n) (\(.ok) ok)"
           + (if $i > 0 then " \(if .clean - $r[0].clean >= 0 then "+" else "" end)\(.clean - $r[0].clean)"
              else "" end)] | join(" | ")) + " |")
' "$out/runs.jsonl" > "$out/ablations.md"
echo "ablations.sh: $out/ablations.md" >&2
exit "$status"
