#!/usr/bin/env bash
# Reports the committed fixture run folder tests/report/fixture-M and compares report.md with
# tests/report/expected-M.md byte for byte; checks every figure; then removes a CSV and expects
# the exact message; with trial 0 failed the figures show trial 1. Regenerate the fixtures and
# expectations with: make golden
set -euo pipefail
source "$(dirname "$0")/common.sh"
"$bin" report "$tmp/run" --quiet
diff "$here/expected-$m.md" "$tmp/run/report/report.md" || fail "report.md differs from expected-$m.md (make golden)"
check_png() {  # file width height
  file "$1" | grep -q "PNG image data, $2 x $3," || fail "$1 is not a $2x$3 PNG: $(file "$1")"
}
check_png "$tmp/run/report/fig6.png" 840 450
# Fig 6's legend names the run's own object kinds (grey = striped surface) and their diameters
[ "$m" = h ] && legend="grey: conductive (1.5 cm); white: plain (1.5 cm); " || legend="white: large (3 cm), small (1.5 cm); "
"$bin" report "$tmp/run" --format svg --quiet
grep -q ">${legend}blue path, red: gripper closed, green: start<" "$tmp/run/report/fig6.svg" ||
  fail "fig6 legend: $(grep -o '>[^<]*green: start<' "$tmp/run/report/fig6.svg")"
"$bin" report "$tmp/run" --quiet
if [ "$m" = h ]; then
  check_png "$tmp/run/report/fig7.png" 800 500
  for f in fig8 fig9 fig10 fig11; do check_png "$tmp/run/report/$f.png" 800 700; done
  "$bin" report "$tmp/run" --format svg --quiet
  for f in fig7 fig8 fig9 fig10 fig11; do
    grep -q "<svg" "$tmp/run/report/$f.svg" || fail "$f.svg is not an SVG"
  done
  # no reentrant weights at all (model.reentry = false) is not "matched >= 2x crossed"
  cp -r "$here/fixture-h" "$tmp/no-reentry"
  awk -F, -v OFS=, 'NR > 1 { for (i = 4; i <= 11; ++i) $i = 0 } 1' "$here/fixture-h/weights.csv" > "$tmp/no-reentry/weights.csv"
  "$bin" report "$tmp/no-reentry" --quiet
  grep -q "^| Fig 10 | final matched reentrant weights .* | 0.0000 vs 0.0000, n=2 | \*\*no\*\* |$" "$tmp/no-reentry/report/report.md" ||
    fail "all-zero reentrant weights pass the matched >= 2x crossed claim"
  missing=sync.csv
else
  file "$tmp/run/report/fig5.png" | grep -q "PNG image data" || fail "fig5.png is not a PNG"
  # trials that failed count for nothing: with every trial marked failed no claim holds
  cp -r "$here/fixture-s" "$tmp/failed"
  sed -i '2,$ s/,ok,/,failed,/' "$tmp/failed/trials.csv"
  "$bin" report "$tmp/failed" --quiet
  grep -q "^0 of 7 claims hold" "$tmp/failed/report/report.md" || fail "a claim holds on a run whose trials all failed"
  # the figures show the first trial that finished
  cp -r "$here/fixture-s" "$tmp/first-failed"
  sed -i '2 s/,ok,/,failed,/' "$tmp/first-failed/trials.csv"
  "$bin" report "$tmp/first-failed" --quiet
  grep -q "^\*Fig 5: mean SMM activation of trial 1 " "$tmp/first-failed/report/report.md" &&
    grep -q "^\*Fig 6: trajectory of trial 1 " "$tmp/first-failed/report/report.md" ||
    fail "with trial 0 failed, Figs 5 and 6 should show trial 1"
  missing=table1.csv
fi
rm "$tmp/run/$missing"
set +e
msg=$("$bin" report "$tmp/run" 2>&1)
code=$?
set -e
[ $code -eq 2 ] || fail "a missing $missing should exit 2, got $code"
[ "$msg" = "$tmp/run/$missing: missing: $tmp/run is not a finished run folder (run \`categorize run\` to completion first)" ] ||
  fail "message: $msg"
echo "report $m: report.md as expected, figures valid, missing $missing named"
