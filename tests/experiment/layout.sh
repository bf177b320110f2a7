#!/usr/bin/env bash
# objects.csv holds the layout at step 0 and again at the end of the encounter with which the
# robot has met 10 objects of each kind (Fig 6's "after" window), with every present object where it
# then stood.
source "$(dirname "$0")/../support/script.sh"
repo=$arg2
"$bin" run "$repo/experiments/default.toml" --trials 1 --quiet --set experiment.max_steps=6000 \
  --set experiment.stop_encounters=1000 --out "$tmp/run" > /dev/null || true
# the step of the encounter after which each kind has 10
ten=$(awk -F, 'NR > 1 { n[$7]++; if (!done && n["plain"] >= 10 && n["conductive"] >= 10) { print $5; done = 1 } }' \
  "$tmp/run/encounters.csv")
[ -n "$ten" ] || fail "the trial did not meet 10 of each kind in 6000 steps"
steps=$(awk -F, 'NR > 1 { print $2 }' "$tmp/run/objects.csv" | sort -n | uniq -c | awk '{ print $2 ":" $1 }' | paste -sd' ')
[ "$steps" = "0:40 $ten:40" ] || fail "layouts at steps (step:objects) '$steps', expected '0:40 $ten:40'"
# and it is the layout of that moment: collected objects were put back elsewhere
moved=$(awk -F, 'NR > 1 { k = $3; if ($2 == 0) p[k] = $5 "," $6; else if ($5 "," $6 != p[k]) n++ }
  END { print n + 0 }' "$tmp/run/objects.csv")
[ "$moved" -gt 0 ] || fail "the layout at step $ten is the start layout again"
echo "layout ($moved objects moved): 40 objects at step 0 and at step $ten (10 of each kind met)"
