#!/usr/bin/env bash
# Remakes the tool targets' seeds (corpus/<target>/loop-*) from a short closed loop, with the
# binaries of a build tree:  tests/fuzz/make-corpus.sh [BUILD_DIR]   (default: build)
# The loop runs the README's controller for 1.6 s of examples/scenarios/step-14cm.yaml (the
# trot starts at 1 s) with a 40 x 30 depth image and a 0.8 m map at 4 cm, so that a cloud and a
# map frame fit the targets' MAX_LEN. Each
# seed is the RobotModel frame and the frames one tool reads over a few ticks, cut by stamp
# with `frames select`; one seed per target is JSON Lines (frames cat --json). Inputs kept from
# fixed crashes (corpus/<target>/crash-*) are not touched.
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$src/build}" && pwd)
bin=$build/tools
corpus=$src/tests/fuzz/corpus
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export PATH="$bin:$PATH"

sed -e "s|\.\./robots/|$src/examples/robots/|" -e 's|^  rate: 20$|  rate: 20\n  width: 40\n  height: 30|' \
  "$src/examples/scenarios/step-14cm.yaml" >"$tmp/step.yaml"
simulate --scenario "$tmp/step.yaml" --duration 1.6 \
  --controller 'map-fuse --length-x 0.8 --length-y 0.8 --resolution 0.04 | map-score | footholds |
                com-plan | wbc-step' \
  --record "$tmp/loop.strd" >/dev/null || true  # 1.6 s never reaches the scenario's goal
[ -s "$tmp/loop.strd" ]

# seed TARGET NAME TYPES SINCE UNTIL: the RobotModel frame, then TYPES with stamps in [SINCE, UNTIL].
seed() {
  local target=$1 name=$2 types=$3 since=$4 until=$5
  mkdir -p "$corpus/$target"
  { frames select --type RobotModel "$tmp/loop.strd"
    frames select --type "$types" --since "$since" --until "$until" "$tmp/loop.strd"
  } >"$corpus/$target/loop-$name.strd"
}
json() {
  frames cat --json "$corpus/$1/loop-$2.strd" >"$corpus/$1/loop-$2.jsonl"
}

rm -f "$corpus"/{map_fuse,map_score,footholds,com_plan,wbc_step,frames_report}/loop-*
seed map_fuse stand PointCloud,RobotState 0.50 0.51
seed map_fuse trot PointCloud,RobotState 1.50 1.51
json map_fuse stand
seed map_score stand ElevationMap,RobotState 0.50 0.51
seed map_score trot ElevationMap,RobotState 1.50 1.51
json map_score trot
for t in stand:0.50:0.51 trot:1.50:1.52; do
  IFS=: read -r name since until <<<"$t"
  seed footholds "$name" RobotState,VelocityCommand,ElevationMap "$since" "$until"
  seed com_plan "$name" RobotState,VelocityCommand,ContactSchedule,Footholds "$since" "$until"
  seed wbc_step "$name" RobotState,MotionPlan,SwingTrajectories,ContactSchedule,ElevationMap \
    "$since" "$until"
done
json footholds trot
json com_plan trot
json wbc_step trot
# frames report reads a whole record: every type but the big ones, around the start of the trot.
seed frames_report run RobotState,VelocityCommand,ContactSchedule,Footholds,JointCommand,Event \
  0.98 1.05
du -sh "$corpus"/*
