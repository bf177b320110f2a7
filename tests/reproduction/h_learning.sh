#!/usr/bin/env bash
# [H] at reduced scale (4 trials, 25 plain encounters each), with and without learning.
# Tolerances (stated here, measured from encounters.csv; "explored" = the gripper closed):
#  - without learning (model.eta = 0) plain objects keep being explored: the fraction explored
#    among plain encounters 11-25 is at least 80 % of the fraction among encounters 1-10;
#  - with learning that late fraction is at least 0.15 below the one without learning.
source "$(dirname "$0")/../support/script.sh"
repo=$arg2
args=(run "$repo/experiments/default.toml" --trials 4 --jobs 2 --quiet --set experiment.stop_encounters=25)
"$bin" "${args[@]}" --out "$tmp/learn" > /dev/null || true
"$bin" "${args[@]}" --set model.eta=0 --out "$tmp/none" > /dev/null || true
# fraction of plain encounters with ordinal in [lo, hi] that were explored or collected
fraction() {
  awk -F, -v lo=$2 -v hi=$3 'NR > 1 && $7 == "plain" && $4 >= lo && $4 <= hi {
    n++; if ($8 == "explored" || $8 == "collected") e++ } END { printf "%.3f", n ? e / n : 0 }' "$1/encounters.csv"
}
none_early=$(fraction "$tmp/none" 1 10)
none_late=$(fraction "$tmp/none" 11 25)
learn_late=$(fraction "$tmp/learn" 11 25)
echo "plain explored: eta=0 early $none_early late $none_late; learning late $learn_late"
awk -v e=$none_early -v l=$none_late 'BEGIN { exit !(l >= 0.8 * e && e > 0) }' ||
  fail "without learning plain objects should keep being explored ($none_early -> $none_late)"
awk -v n=$none_late -v l=$learn_late 'BEGIN { exit !(l <= n - 0.15) }' ||
  fail "learning should make plain objects ignored (late $learn_late vs $none_late without learning)"
