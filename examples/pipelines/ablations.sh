#!/usr/bin/env bash
# The thesis' ablations as parameter sets of sweep.sh, on the same scenarios and seeds, into
# one CSV (column params names the set):
#   full           map-fuse | map-score | footholds | com-plan | wbc-step
#   no-terrain     footholds --no-terrain        (footholds without perception, chapter 3)
#   torso          com-plan --mode torso         (torso control instead of the optimization, 4.1)
#   no-kinematic   com-plan --kinematic none     (without the constraints of Eq. 4.22, 4.3)
#   plane-normal   wbc-step --friction-normal plane (friction cones on the plane normal, ch. 5)
# Every other option goes to sweep.sh (--scenarios, --seeds, --seed-list, --duration, --jobs,
# --sshloginfile, --build, --hold, --dry-run, --timing); --out defaults to ablations-out.
# Usage: ablations.sh [sweep.sh options]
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
while [ $# -gt 0 ]; do
  case $1 in
    --out) out=$2; shift 2 ;;
    --params|--controller) echo "ablations.sh: $1: the sets are the ablations" >&2; exit 64 ;;
    *) args+=("$1"); shift ;;
  esac
done
"$here/sweep.sh" --params "$params" --out "$out" "${args[@]}"
