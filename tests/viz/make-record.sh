#!/bin/sh
# The record the viewer tests look at: the 14 cm step scenario through the whole perceptive
# pipeline for its first 6 s (the trot starts at 1 s; by 6 s the front feet are on the step).
#   make-record.sh TOOLS_DIR SOURCE_DIR RECORD
set -eu
tools=$1
src=$2
record=$3
PATH="$tools:$PATH"
export PATH
status=0
simulate --scenario "$src/examples/scenarios/step-14cm.yaml" --duration 6 \
  --controller 'map-fuse | map-score | footholds | com-plan | wbc-step' \
  --record "$record" > /dev/null || status=$?
# 1: the scenario's goal is not reached in 6 s, which is expected here.
[ "$status" -eq 0 ] || [ "$status" -eq 1 ]
