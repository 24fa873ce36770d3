#!/usr/bin/env bash
# The terrain benchmark suite (README.md, "The terrain benchmark suite"): every cell (terrain
# family x difficulty) x seed as one closed-loop run of the full perceptive pipeline, through
# sweep.sh and GNU parallel, gathered into one CSV, a success table and a heat map.
#
#   examples/terrains/make_suite.py   one scenario per cell and seed (the seed jitters the
#                                     terrain's placement, the start pose, a 1 cm rough overlay)
#   sweep.sh --runs                   simulate + frames report per run, in parallel
#   jq, gnuplot                       suite.csv, success.md, heatmap.png
#
# Usage: terrain-suite.sh [options]
#   --seeds N              seeds 1..N per cell (default 20), or --seed-list '3 7'
#   --families 'a b'       only these families (make_suite.py --list names them; default all)
#   --cells 'f:d f:d'      only these cells, e.g. 'step-up-down:20cm gap:15cm' (instead of
#                          --families)
#   --params FILE          parameter sets for sweep.sh (NAME<TAB>CONTROLLER lines; default the
#                          full loop, set "default"); the table and map get one block per set
#   --jobs N               parallel runs (default 1: one closed loop already uses ~1.5 cores)
#   --build DIR            a build directory: DIR/tools is put first in PATH
#   --out DIR              everything below (default suite-out)
#   --hold                 simulate --hold instead of a controller (tests the suite itself)
#   --duration T           simulated seconds instead of each scenario's (tests)
#   --sshloginfile FILE    passed to sweep.sh (other hosts with the same paths)
#   --dry-run              write the scenarios, print the runs and exit
#   --report-only          no runs: `frames report` again on DIR's records (e.g. with a newer
#                          frames), then the CSV, table and maps
# Output: DIR/suite.csv (one row per run: family, difficulty, seed, params, success, clean,
# the report's numbers), DIR/success.md (per cell: clean runs / runs, and successes),
# (N zmp: clean runs with zmp_violations > 0),
# DIR/heatmap.png (family x difficulty, the fraction of clean runs; one per parameter set
# other than "default": heatmap-SET.png), DIR/scenarios, DIR/cells.tsv, DIR/runs (records,
# reports, logs). A run is clean when it succeeds with zero hip-to-foot violations.
# Run time: a run is one scenario of 12-20 s simulated; on an idle 2-core machine with --jobs 1
# the loop runs at about real time (README: rtf ~1.1), so one run takes 15-25 s of wall time
# including start-up. The whole suite is 52 cells; with 20 seeds 1040 runs: about 6 hours.
# Exit: 0 when every run produced a report (whatever its result), 1 otherwise.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
python=/usr/bin/python3
[ -x "$python" ] || python=python3
nseeds=20
seeds=""
families=""
cells=""
params=""
jobs=1
out=suite-out
dry=""
report_only=""
sweep_args=()
while [ $# -gt 0 ]; do
  case $1 in
    --seeds) nseeds=$2; shift 2 ;;
    --seed-list) seeds=$2; shift 2 ;;
    --families) families=$2; shift 2 ;;
    --cells) cells=$2; shift 2 ;;
    --params) params=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --build) PATH="$(cd "$2" && pwd)/tools:$PATH"; export PATH; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --hold) sweep_args+=(--hold); shift ;;
    --duration) sweep_args+=(--duration "$2"); shift 2 ;;
    --sshloginfile) sweep_args+=(--sshloginfile "$2"); shift 2 ;;
    --dry-run) dry=1; shift ;;
    --report-only) report_only=1; shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "terrain-suite.sh: unknown option $1 (see --help)" >&2; exit 64 ;;
  esac
done
for tool in jq gnuplot; do
  command -v "$tool" > /dev/null || { echo "terrain-suite.sh: $tool not found" >&2; exit 69; }
done

mkdir -p "$out"
out=$(cd "$out" && pwd)
if [ -n "$report_only" ]; then
  [ -s "$out/runs.jsonl" ] || { echo "terrain-suite.sh: no $out/runs.jsonl" >&2; exit 66; }
  command -v frames > /dev/null || { echo "terrain-suite.sh: frames not found" >&2; exit 69; }
  while IFS= read -r line; do
    file=$(jq -r .scenario_file <<< "$line")
    name="$(basename "$file" .yaml)-s$(jq -r .seed <<< "$line")-$(jq -r .params <<< "$line")"
    report=null
    if [ -s "$out/runs/$name.strd" ] && frames --json report --scenario "$file" \
         "$out/runs/$name.strd" > "$out/runs/$name.json" 2>> "$out/runs/$name.log"; then
      report=$(cat "$out/runs/$name.json")
    fi
    jq -c --argjson report "$report" '.report = $report' <<< "$line"
  done < "$out/runs.jsonl" > "$out/runs.jsonl.new"
  mv "$out/runs.jsonl.new" "$out/runs.jsonl"
else
gen=(--out "$out")
if [ -n "$seeds" ]; then gen+=(--seed-list "$seeds"); else gen+=(--seeds "$nseeds"); fi
if [ -n "$cells" ]; then
  gen+=(--cells "$(echo $cells | tr ' ' ',')")
elif [ -n "$families" ]; then
  gen+=(--families "$(echo $families | tr ' ' ',')")
fi
rm -rf "$out/scenarios"
"$python" "$here/terrains/make_suite.py" "${gen[@]}" || exit 64
tail -n +2 "$out/cells.tsv" | cut -f 1,4 > "$out/suite-runs.tsv"
[ -n "$params" ] && sweep_args+=(--params "$params")
[ -n "$dry" ] && sweep_args+=(--dry-run)
"$here/pipelines/sweep.sh" --runs "$out/suite-runs.tsv" --jobs "$jobs" --out "$out" \
  "${sweep_args[@]}"
[ -n "$dry" ] && exit 0
fi

# suite.csv: runs.jsonl (one line per run, sweep.sh) joined with cells.tsv on the file.
jq -rs --rawfile cells "$out/cells.tsv" '
  ($cells | split("\n") | .[1:] | map(select(length > 0) | split("\t"))
   | map({key: .[0], value: {family: .[1], difficulty: .[2]}}) | from_entries) as $cell
  | ["family", "difficulty", "seed", "params", "exit", "success", "clean", "fell",
     "fell_time", "fell_reason", "sim_time", "distance", "vel_rms", "hip_foot_min",
     "hip_foot_max", "hip_foot_violations", "zmp_margin_min", "zmp_violations",
     "zmp_violations_tracked", "zmp_violation_first", "motion_plans",
     "cop_margin_min", "slip_max", "slip_max_time", "scenario_file"] as $cols
  | ($cols | @csv),
    (.[] | . as $r | ($r.report // {}) as $p | ($cell[$r.scenario_file] // {}) as $c
     | ($p + {family: $c.family, difficulty: $c.difficulty, seed: $r.seed, params: $r.params,
              exit: $r.exit, scenario_file: $r.scenario_file,
              clean: (($p.success == true) and ($p.hip_foot_violations == 0))})
     | [$cols[] as $k | .[$k]] | @csv)
' "$out/runs.jsonl" > "$out/suite.csv"

# success.md and the heat maps, from the same join. Difficulties in the generator's order.
jq -rs --rawfile cells "$out/cells.tsv" '
  ($cells | split("\n") | .[1:] | map(select(length > 0) | split("\t"))) as $rows
  | ($rows | map({key: .[0], value: {family: .[1], difficulty: .[2]}}) | from_entries) as $cell
  | ($rows | reduce .[] as $x ([]; if index([$x[1]]) then . else . + [$x[1]] end)) as $families
  | ($rows | reduce .[] as $x ({}; .[$x[1]] = ((.[$x[1]] // []) as $d
        | if ($d | index([$x[2]])) then $d else $d + [$x[2]] end))) as $diffs
  | (map(.params) | reduce .[] as $p ([]; if index([$p]) then . else . + [$p] end)) as $sets
  | $sets[] as $set
  | (map(select(.params == $set))) as $runs
  | "## \($set)\n",
    "| family | " + ([range(0; ($diffs | map(length) | max))] | map("difficulty \(. + 1)")
                     | join(" | ")) + " |",
    "|---|" + ([range(0; ($diffs | map(length) | max))] | map("---") | join("|")) + "|",
    ($families[] as $f
     | "| \($f) | " + ($diffs[$f] | map(. as $d
         | ($runs | map(select($cell[.scenario_file] == {family: $f, difficulty: $d}))) as $c
         | ($c | map(select(.report.success == true and .report.hip_foot_violations == 0))
              | length) as $clean
         | ($c | map(select(.report.success == true)) | length) as $ok
         | ($c | map(select(.report.success == true and .report.hip_foot_violations == 0
                            and (.report.zmp_violations // 0) > 0)) | length) as $zmp
         | "\($d): **\($clean)/\($c | length)** (\($ok) ok" +
           (if $zmp > 0 then ", \($zmp) zmp" else "" end) + ")") | join(" | ")) + " |"),
    ""
' "$out/runs.jsonl" > "$out/success.md.body"
{
  echo "# Terrain suite: clean runs / runs per cell"
  echo
  echo "Clean: the scenario's goal reached without a fall and zero hip-to-foot violations;"
  echo "(N ok): successes, clean or not; (N zmp): clean runs with zmp_violations > 0 (accepted"
  echo "plans whose ZMP leaves the support, frames(1)). Made by examples/pipelines/terrain-suite.sh."
  echo
  cat "$out/success.md.body"
} > "$out/success.md"
rm -f "$out/success.md.body"

# Heat map data per set: x = difficulty index, y = family index, z = clean fraction, label.
for set in $(jq -r '.params' "$out/runs.jsonl" | awk '!seen[$0]++'); do
  data="$out/heatmap-$set.dat"
  jq -rs --arg set "$set" --rawfile cells "$out/cells.tsv" '
    ($cells | split("\n") | .[1:] | map(select(length > 0) | split("\t"))) as $rows
    | ($rows | map({key: .[0], value: {family: .[1], difficulty: .[2]}}) | from_entries) as $cell
    | ($rows | reduce .[] as $x ([]; if index([$x[1]]) then . else . + [$x[1]] end)) as $families
    | ($rows | reduce .[] as $x ({}; .[$x[1]] = ((.[$x[1]] // []) as $d
          | if ($d | index([$x[2]])) then $d else $d + [$x[2]] end))) as $diffs
    | map(select(.params == $set)) as $runs
    | range(0; $families | length) as $i | $families[$i] as $f
    | range(0; $diffs[$f] | length) as $j | $diffs[$f][$j] as $d
    | ($runs | map(select($cell[.scenario_file] == {family: $f, difficulty: $d}))) as $c
    | ($c | map(select(.report.success == true and .report.hip_foot_violations == 0))
         | length) as $clean
    | [$j, $i, (if ($c | length) > 0 then $clean / ($c | length) else 0 end),
       "\($d) \($clean)/\($c | length)", $f] | @tsv
  ' "$out/runs.jsonl" > "$data"
  png="$out/heatmap-$set.png"
  [ "$set" = default ] && png="$out/heatmap.png"
  nf=$(cut -f 2 "$data" | sort -un | wc -l)
  gnuplot <<PLOT
set terminal pngcairo size 1000,$((120 + 45 * nf)) font ",10"
set output "$png"
set title "terrain suite ($set): fraction of clean runs per cell"
set datafile separator "\t"
set palette defined (0 "#c0392b", 0.5 "#f1c40f", 1 "#27ae60")
set cbrange [0:1]
set xrange [-0.5:5.5]
set yrange [$nf - 0.5:-0.5]
set xlabel "difficulty (easiest to hardest)"
unset xtics
set ytics scale 0
set ytics ($(cut -f 2,5 "$data" | sort -un | awk -F '\t' '{printf "%s\"%s\" %s", (NR > 1 ? ", " : ""), $2, $1}'))
plot "$data" using 1:2:(0.5):(0.5):3 with boxxyerror fillcolor palette fillstyle solid notitle, \
     "" using 1:2:4 with labels font ",9" notitle
PLOT
done
echo "terrain-suite.sh: $out/suite.csv, $out/success.md, $(cd "$out" && ls heatmap*.png | tr "\n" " ")" >&2
missing=$(jq -rs 'map(select(.report == null)) | length' "$out/runs.jsonl")
[ "$missing" -eq 0 ] || { echo "terrain-suite.sh: $missing runs without a report" >&2; exit 1; }
