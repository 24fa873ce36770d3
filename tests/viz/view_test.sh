#!/bin/sh
# frames view in Debian's chromium through playwright-core (view_check.cjs): at the first time
# both front feet stand on the 14 cm platform. Exit 77 (skip) without node.
#   view_test.sh FRAMES RECORD TESTS_DIR NODE_DIR OUT_DIR
set -eu
frames=$1
record=$2
src=$3
node_dir=$4
out=$5
here=$(cd "$(dirname "$0")" && pwd)
"$here/npm-install.sh" "$src" "$node_dir" || exit $?
mkdir -p "$out"
"$frames" view "$record" -o "$out/run.html"
# LF and RF (legs 0 and 1) in contact, more than 12 cm up: on the platform.
t=$("$frames" csv --type RobotState \
  --fields feet[0].contact,feet[0].position.z,feet[1].contact,feet[1].position.z "$record" |
  awk -F, 'NR > 1 && $3 == 1 && $4 > 0.12 && $5 == 1 && $6 > 0.12 { print $1; exit }')
[ -n "$t" ] || { echo "view_test.sh: the front feet never stand on the step in $record" >&2; exit 1; }
node "$here/view_check.cjs" "$node_dir" "$out/run.html" "$out/view.png" "$t"
