#!/bin/sh
# Installs the test-only JavaScript packages pinned by tests/package.json and its lock file
# into a folder of the build tree (npm ci: exactly the locked versions), once per lock file.
# Run by the tests that need them, never at build time. Exit 77 (CTest's skip) without node.
#   npm-install.sh TESTS_DIR NODE_DIR
set -eu
src=$1
dir=$2
command -v node > /dev/null 2>&1 && command -v npm > /dev/null 2>&1 || {
  echo "npm-install.sh: node or npm not found: skipped" >&2
  exit 77
}
mkdir -p "$dir"
# One install at a time (ctest -j runs the tests that need it together).
exec 9> "$dir/.lock"
flock 9
if [ -f "$dir/node_modules/.stride-lock" ] && cmp -s "$src/package-lock.json" "$dir/node_modules/.stride-lock"; then
  exit 0
fi
cp "$src/package.json" "$src/package-lock.json" "$dir/"
# playwright-core downloads no browser (that is the playwright package); the tests use Debian's
# chromium.
(cd "$dir" && npm ci --ignore-scripts --no-audit --no-fund --loglevel=error)
cp "$src/package-lock.json" "$dir/node_modules/.stride-lock"
