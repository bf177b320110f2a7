#!/usr/bin/env bash
# objects.csv holds the layout at step 0, at the end of the encounter with which the robot has met
# 10 objects of each kind (Fig 6's "after" window), at the end of each [S] phase and at the end of
# the trial, with every present object where it then stood.
source "$(dirname "$0")/../support/script.sh"
repo=$arg2
layouts() {  # step:objects of each layout in objects.csv
  awk -F, 'NR > 1 { print $2 }' "$1/objects.csv" | sort -n | uniq -c | awk '{ print $2 ":" $1 }' | paste -sd' '
}
"$bin" run "$repo/experiments/default.toml" --trials 1 --quiet --set experiment.max_steps=6000 \
  --set experiment.stop_encounters=1000 --out "$tmp/run" > /dev/null || true
# the step of the encounter after which each kind has 10
ten=$(awk -F, 'NR > 1 { n[$7]++; if (!done && n["plain"] >= 10 && n["conductive"] >= 10) { print $5; done = 1 } }' \
  "$tmp/run/encounters.csv")
[ -n "$ten" ] || fail "the trial did not meet 10 of each kind in 6000 steps"
steps=$(layouts "$tmp/run")
[ "$steps" = "0:40 $ten:40 6000:40" ] || fail "layouts at steps (step:objects) '$steps', expected '0:40 $ten:40 6000:40'"
# and it is the layout of that moment: collected objects were put back elsewhere
moved=$(awk -F, -v s="$ten" 'NR > 1 { k = $3; if ($2 == 0) p[k] = $5 "," $6; else if ($2 == s && $5 "," $6 != p[k]) n++ }
  END { print n + 0 }' "$tmp/run/objects.csv")
[ "$moved" -gt 0 ] || fail "the layout at step $ten is the start layout again"
echo "[H] layout ($moved objects moved): 40 objects at step 0, at step $ten (10 of each kind met) and at the end"

# [S]: also at the encounters that end the before and learning phases; the after phase ends the trial
"$bin" run "$repo/experiments/graspable-pegs.toml" --trials 1 --quiet --set experiment.measure_encounters=2 \
  --set experiment.learning_encounters=3 --out "$tmp/s" > /dev/null || fail "the short [S] run failed"
end=$(awk -F, 'NR == 2 { print $3 }' "$tmp/s/trials.csv")
ends=$(awk -F, 'NR == FNR { if (FNR > 1) ph[$2] = $3; next }
  FNR > 1 { if (prev != "" && ph[$3] != prev) print last; prev = ph[$3]; last = $5 }' "$tmp/s/phases.csv" \
  "$tmp/s/encounters.csv" | paste -sd' ')
[ "$(wc -w <<< "$ends")" = 2 ] || fail "expected two phase changes in encounters.csv, found '$ends'"
set -- $ends
steps=$(layouts "$tmp/s")
[ "$steps" = "0:40 $1:40 $2:40 $end:40" ] || fail "[S] layouts at steps '$steps', expected '0:40 $1:40 $2:40 $end:40'"
echo "[S] layout: 40 objects at step 0, at the ends of the before ($1) and learning ($2) phases and at the end ($end)"
