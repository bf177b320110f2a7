#!/usr/bin/env bash
# [S] at reduced scale (4 trials of the Table 1 protocol, 10 measured encounters per kind, 60
# learning encounters), with and without learning. Tolerances (stated here, from table1.csv;
# measured on 15 Dec: small 24.3 -> 6.8 steps with learning, 24.3 -> 21.6 without):
#  - without learning (model.eta = 0) large pegs keep being grasped (after >= 80 % of before) and
#    the circling of small pegs does not shorten (after >= 80 % of before);
#  - with learning small pegs are circled at most half as long after as before, and at most 60 %
#    as long as after the same protocol without learning.
source "$(dirname "$0")/../support/script.sh"
repo=$arg2
args=(run "$repo/experiments/graspable-pegs.toml" --trials 4 --jobs 2 --quiet
      --set experiment.measure_encounters=10 --set experiment.learning_encounters=60)
"$bin" "${args[@]}" --set model.eta=0 --out "$tmp/none" > /dev/null || true
"$bin" "${args[@]}" --out "$tmp/learn" > /dev/null || true
value() { awk -F, -v m=$2 -v p=$3 -v ph=$4 '$1 == m && $2 == p && $3 == ph { print $4 }' "$1/table1.csv"; }
before=$(value "$tmp/none" grasped large before)
after=$(value "$tmp/none" grasped large after)
echo "eta=0: large pegs grasped $before -> $after (of 10)"
awk -v b=$before -v a=$after 'BEGIN { exit !(b > 0 && a >= 0.8 * b) }' ||
  fail "without learning large pegs should keep being grasped ($before -> $after)"
none_before=$(value "$tmp/none" steps_around small before)
none_after=$(value "$tmp/none" steps_around small after)
learn_before=$(value "$tmp/learn" steps_around small before)
learn_after=$(value "$tmp/learn" steps_around small after)
echo "steps around small pegs: eta=0 $none_before -> $none_after; learning $learn_before -> $learn_after"
awk -v b=$none_before -v a=$none_after 'BEGIN { exit !(b > 0 && a >= 0.8 * b) }' ||
  fail "without learning the circling of small pegs should not shorten ($none_before -> $none_after)"
awk -v b=$learn_before -v a=$learn_after -v n=$none_after 'BEGIN { exit !(a <= 0.5 * b && a <= 0.6 * n) }' ||
  fail "learning should halve the circling of small pegs ($learn_before -> $learn_after; $none_after without learning)"
