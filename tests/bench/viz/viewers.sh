#!/bin/sh
# Speed and size of the viewers on a record (issue 19's targets: frames mcap <= 10 s and the
# frames view page <= 30 MB for the demo record, the page ready within 5 s of loading). Reports,
# never asserts. The page timing needs node, the npm packages of tests/package.json (installed
# by tests/viz/npm-install.sh) and Debian's chromium.
#   viewers.sh BUILD_DIR RECORD
set -eu
build=$(cd "$1" && pwd)
record=$2
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../../.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
frames="$build/tools/frames"
seconds() { date +%s.%N; }
t0=$(seconds)
"$frames" mcap "$record" -o "$out/run.mcap"
t1=$(seconds)
"$frames" view "$record" -o "$out/run.html"
t2=$(seconds)
echo "record:      $(stat -c %s "$record") bytes"
echo "frames mcap: $(echo "$t1 - $t0" | bc) s, $(stat -c %s "$out/run.mcap") bytes"
echo "frames view: $(echo "$t2 - $t1" | bc) s, $(stat -c %s "$out/run.html") bytes"
node_dir="$build/tests/viz/node"
if "$src/tests/viz/npm-install.sh" "$src/tests" "$node_dir"; then
  node "$here/page_ready.cjs" "$node_dir" "$out/run.html"
fi
