#!/bin/sh
# frames mcap against an independent reader (@mcap/core, @mcap/support, @mcap/nodejs from npm,
# pinned in tests/package.json): CRCs, the channel list and the message counts against
# `frames stats`, for each chunk compression. Exit 77 (skip) without node.
#   mcap_test.sh FRAMES RECORD TESTS_DIR NODE_DIR OUT_DIR
set -eu
frames=$1
record=$2
src=$3
node_dir=$4
out=$5
here=$(cd "$(dirname "$0")" && pwd)
"$here/npm-install.sh" "$src" "$node_dir" || exit $?
mkdir -p "$out"
"$frames" --json stats "$record" > "$out/stats.jsonl"
for compression in zstd lz4 none; do
  "$frames" mcap "$record" -o "$out/run-$compression.mcap" --compression "$compression"
  node "$here/mcap_check.cjs" "$node_dir" "$out/run-$compression.mcap" "$out/stats.jsonl"
done
