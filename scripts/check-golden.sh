#!/usr/bin/env bash
# Runs one golden case and compares every expected file byte for byte.
# Usage: scripts/check-golden.sh path/to/categorize tests/golden/CASE
# On a difference: prints it; `make golden` regenerates the expected files (review the diff!).
set -euo pipefail
bin=$1
case_dir=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin" run "$case_dir/experiment.toml" --out "$tmp/run" --quiet >/dev/null || true
status=0
for f in "$case_dir"/expected/*; do
  name=$(basename "$f")
  if ! cmp -s "$f" "$tmp/run/$name"; then
    echo "golden mismatch: $name (regenerate with: make golden)"
    diff <(head -c 20000 "$f") <(head -c 20000 "$tmp/run/$name" 2>/dev/null) | head -20 || true
    status=1
  fi
done
for f in "$tmp"/run/*; do
  name=$(basename "$f")
  [ -f "$f" ] && [ "$name" != manifest.json ] && [ "$name" != program.txt ] && [ ! -e "$case_dir/expected/$name" ] && { echo "golden: new file $name not in $case_dir/expected"; status=1; }
done
exit $status
