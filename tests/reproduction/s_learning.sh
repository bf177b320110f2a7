#!/usr/bin/env bash
# [S] at reduced scale (4 trials of the Table 1 protocol, 10 measured encounters per kind, 60
# learning encounters), with learning off (model.eta = 0): large pegs keep being grasped after
# the learning phase: mean grasped after >= 80 % of before (from table1.csv).
source "$(dirname "$0")/../support/script.sh"
repo=$arg2
"$bin" run "$repo/experiments/graspable-pegs.toml" --trials 4 --jobs 2 --quiet --set model.eta=0 \
  --set experiment.measure_encounters=10 --set experiment.learning_encounters=60 --out "$tmp/none" > /dev/null || true
value() { awk -F, -v p=$2 -v ph=$3 '$1 == "grasped" && $2 == p && $3 == ph { print $4 }' "$1/table1.csv"; }
before=$(value "$tmp/none" large before)
after=$(value "$tmp/none" large after)
echo "eta=0: large pegs grasped $before -> $after (of 10)"
awk -v b=$before -v a=$after 'BEGIN { exit !(b > 0 && a >= 0.8 * b) }' ||
  fail "without learning large pegs should keep being grasped ($before -> $after)"
