#!/usr/bin/env bash
# Regenerates the golden run folders: for each tests/golden/CASE/experiment.toml, runs it and
# keeps its outputs (CSVs and config.toml; not manifest.json, whose timing changes) in
# tests/golden/CASE/expected/. Usage: scripts/update-golden.sh build/categorize  (or: make golden)
set -euo pipefail
bin=${1:?usage: $0 path/to/categorize}
cd "$(dirname "$0")/.."
for exp in tests/golden/*/experiment.toml; do
  case_dir=$(dirname "$exp")
  tmp=$(mktemp -d)
  "$bin" run "$exp" --out "$tmp/run" --quiet >/dev/null || true
  rm -rf "$case_dir/expected"
  mkdir -p "$case_dir/expected"
  for f in "$tmp"/run/*; do
    name=$(basename "$f")
    [ -f "$f" ] && [ "$name" != manifest.json ] && [ "$name" != program.txt ] && cp "$f" "$case_dir/expected/$name"
  done
  rm -rf "$tmp"
  echo "golden: $case_dir/expected ($(ls "$case_dir/expected" | wc -l) files)"
done
