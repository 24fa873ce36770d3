#!/usr/bin/env bash
# The tick protocol's cost per hop (issue 18), against the pipes' own:
#   1. a ring of HOPS processes relaying one 300-byte frame over pipes in C (pipe_ring's own
#      relays: read, write), and the same ring with `frames cat` as the relays (every frame
#      read, verified and written by the tool skeleton); both per hop, and their ratio;
#   2. in the loop: simulate on flat-trot.yaml with --controller
#      'frames cat | frames cat | frames cat | frames cat | wbc-step' against 'wbc-step', the
#      difference per cat stage per tick.
# Medians of RUNS runs, wall clock and CPU (user + system of every process). Timing, so never a
# test: the machine is shared, compare CPU times (or callgrind counts) across loaded runs.
#
#   tests/bench/loop/protocol_cost.sh [BUILD_DIR] [RUNS] [ROUNDS]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build}
runs=${2:-3}
rounds=${3:-20000}
hops=6
export PATH="$build/tools:$PATH"
ring="$build/tests/bench/loop/pipe_ring"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

# A 300-byte frame: an Event whose text is padded to the size.
event() { printf '{"version":1,"stamp":0.5,"seq":200,"source":"bench","payload_type":"Event","payload":{"level":"Info","code":"bench","text":"%s"}}\n' "$(head -c "$1" /dev/zero | tr '\0' x)"; }
event 200 | frames cat > "$work/frame.strd"
pad=$((200 + 300 - $(stat -c %s "$work/frame.strd")))
event "$pad" | frames cat > "$work/frame.strd"
size=$(stat -c %s "$work/frame.strd")

model=$(lscpu | sed -n 's/^Model name: *//p' | head -1)
echo "machine: $model, $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
c_wall=() c_cpu=() t_wall=() t_cpu=()
for ((r = 0; r < runs; r++)); do
  read -r _ w _ c < <("$ring" "$work/frame.strd" "$rounds" "$hops")
  c_wall+=("$w") c_cpu+=("$c")
  read -r _ w _ c < <("$ring" "$work/frame.strd" "$rounds" "$hops" -- frames cat)
  t_wall+=("$w") t_cpu+=("$c")
done
cw=$(printf '%s\n' "${c_wall[@]}" | median) cc=$(printf '%s\n' "${c_cpu[@]}" | median)
tw=$(printf '%s\n' "${t_wall[@]}" | median) tc=$(printf '%s\n' "${t_cpu[@]}" | median)
printf 'ring of %d, %d-byte frame, %d rounds, median of %d:\n' "$hops" "$size" "$rounds" "$runs"
printf '  C relays      %7.2f us/hop wall  %7.2f us/hop cpu\n' "$cw" "$cc"
printf '  frames cat    %7.2f us/hop wall  %7.2f us/hop cpu\n' "$tw" "$tc"
awk -v a="$tw" -v b="$cw" -v c="$tc" -v d="$cc" \
  'BEGIN { printf "  ratio         %7.2fx wall       %7.2fx cpu (target <= 1.5x)\n", a / b, c / d }'

# In the loop: four frames-cat stages more, per stage per tick.
scenario="$here/../../../examples/scenarios/flat-trot.yaml"
loop() {  # loop CONTROLLER: prints "wall cpu ticks"
  local t
  t=$( { TIMEFORMAT='%R %U %S'; time simulate --scenario "$scenario" --controller "$1" \
    > /dev/null 2> "$work/sim.log"; } 2>&1 ) || true
  local ticks
  ticks=$(sed -n 's/.* \([0-9]*\) ticks.*/\1/p' "$work/sim.log")
  [[ -n $ticks ]] || { echo "simulate failed: $(tail -1 "$work/sim.log")" >&2; exit 1; }
  awk -v t="$ticks" '{ print $1, $2 + $3, t }' <<< "$t"
}
b_wall=() b_cpu=() l_wall=() l_cpu=()
for ((r = 0; r < runs; r++)); do
  read -r w c ticks < <(loop 'wbc-step')
  b_wall+=("$w") b_cpu+=("$c")
  read -r w c ticks < <(loop 'frames cat | frames cat | frames cat | frames cat | wbc-step')
  l_wall+=("$w") l_cpu+=("$c")
done
bw=$(printf '%s\n' "${b_wall[@]}" | median) bc=$(printf '%s\n' "${b_cpu[@]}" | median)
lw=$(printf '%s\n' "${l_wall[@]}" | median) lc=$(printf '%s\n' "${l_cpu[@]}" | median)
printf 'in the loop, flat-trot.yaml, %d ticks, median of %d:\n' "$ticks" "$runs"
printf "  'wbc-step'                 %6.2f s wall  %6.2f s cpu\n" "$bw" "$bc"
printf "  4 x 'frames cat' + wbc-step %6.2f s wall  %6.2f s cpu\n" "$lw" "$lc"
awk -v lw="$lw" -v bw="$bw" -v lc="$lc" -v bc="$bc" -v t="$ticks" 'BEGIN {
  printf "  per hop per tick           %6.1f us wall  %6.1f us cpu\n", 1e6 * (lw - bw) / (4 * t), 1e6 * (lc - bc) / (4 * t) }'
