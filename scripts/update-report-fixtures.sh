#!/usr/bin/env bash
# Regenerates the report fixtures: runs tests/report/fixture-M.toml into tests/report/fixture-M/
# (the run folder without its trials/ folder, which the report does not read) and writes the
# expected report.md. Usage: scripts/update-report-fixtures.sh build/categorize  (or: make golden)
set -euo pipefail
bin=${1:?usage: $0 path/to/categorize}
cd "$(dirname "$0")/.."
for m in h s; do
  rm -rf "tests/report/fixture-$m"
  "$bin" run "tests/report/fixture-$m.toml" --out "tests/report/fixture-$m" --quiet >/dev/null || true
  rm -rf "tests/report/fixture-$m/trials"
  tmp=$(mktemp -d)
  cp -r "tests/report/fixture-$m" "$tmp/run"
  "$bin" report "$tmp/run" --quiet
  cp "$tmp/run/report/report.md" "tests/report/expected-$m.md"
  rm -rf "$tmp"
  echo "report fixture: tests/report/fixture-$m, tests/report/expected-$m.md"
done
