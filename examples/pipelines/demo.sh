#!/usr/bin/env bash
# The README's demo: the thesis' trot over a 14 cm step (up and back down), the whole perceptive
# closed loop against the Bullet simulation, then the report and the thesis' plots of the run.
#   BUILD/demo/step-14cm.strd   the record: every frame every stage sent (frames cat --json …)
#   BUILD/demo/report.txt       frames report (and report.json, the same as one JSON object)
#   BUILD/demo/plots/*.png      CoM, orientation, hip-to-foot, velocity, footholds, map
# Usage: demo.sh BUILD_DIR [SCENARIO]
set -euo pipefail
build=$(cd "$1" && pwd)
here=$(cd "$(dirname "$0")/.." && pwd)
scenario=${2:-$here/scenarios/step-14cm.yaml}
export PATH="$build/tools:$PATH"
out="$build/demo"
mkdir -p "$out"
name=$(basename "$scenario" .yaml)
record="$out/$name.strd"

echo "== simulate --scenario $scenario"
echo "   --controller 'map-fuse | map-score | footholds | com-plan | wbc-step'"
status=0
simulate --scenario "$scenario" --timing \
  --controller 'map-fuse | map-score | footholds | com-plan | wbc-step' \
  --record "$record" > /dev/null || status=$?
# 1 is the robot's outcome (fell or missed the goal), shown in the report; anything else is an
# error of the tools.
if [ "$status" -ne 0 ] && [ "$status" -ne 1 ]; then
  echo "demo: simulate failed with exit status $status" >&2
  exit "$status"
fi

echo "== frames report $record"
frames report --timing "$record" | tee "$out/report.txt"
frames --json report --timing "$record" > "$out/report.json"

echo "== plots: $out/plots"
if command -v gnuplot > /dev/null; then
  "$here/plots/plot-record.sh" "$record" "$out/plots"
  ls "$out/plots"/*.png
else
  echo "demo: gnuplot not found, no plots (./install-deps.sh installs it)"
fi
echo "demo: done; outputs in $out"
