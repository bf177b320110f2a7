#!/usr/bin/env bash
# objects.csv holds the layout at step 0, at the end of the encounter with which the robot has met
# 10 objects of each kind (Fig 6's "after" window), at the end of each [S] phase and at the end of
# the trial (also one cut short by the step cap), with every present object where it then stood.
source "$(dirname "$0")/../support/script.sh"
repo=$arg2
layouts() {  # step:objects of each layout in objects.csv
  awk -F, 'NR > 1 { print $2 }' "$1/objects.csv" | sort -n | uniq -c | awk '{ print $2 ":" $1 }' | paste -sd' '
}
ten_each() {  # the step of the encounter after which each of the two kinds KIND1 KIND2 has 10
  awk -F, -v a="$2" -v b="$3" 'NR > 1 { n[$7]++; if (!done && n[a] >= 10 && n[b] >= 10) { print $5; done = 1 } }' \
    "$1/encounters.csv"
}
expected() {  # step:40 for step 0, the ten-each step, the end of each finished [S] phase, the trial's end
  {
    echo 0
    ten_each "$1" "$2" "$3"
    # before ended with its last encounter if learning encounters follow; learning with its last if
    # it has all LEARNING of them
    awk -F, -v learning="$4" 'NR == FNR { if (FNR > 1) ph[$2] = $3; next }
      FNR > 1 { p = ph[$3]; last[p] = $5; n[p]++ }
      END { if (n["learning"] > 0) print last["before"]; if (n["learning"] == learning) print last["learning"] }' \
      "$1/phases.csv" "$1/encounters.csv"
    awk -F, 'NR == 2 { print $3 }' "$1/trials.csv"
  } | sort -nu | sed 's/$/:40/' | paste -sd' '
}

"$bin" run "$repo/experiments/default.toml" --trials 1 --quiet --set experiment.max_steps=6000 \
  --set experiment.stop_encounters=1000 --out "$tmp/run" > /dev/null || true
ten=$(ten_each "$tmp/run" plain conductive)
[ -n "$ten" ] || fail "the trial did not meet 10 of each kind in 6000 steps"
steps=$(layouts "$tmp/run")
[ "$steps" = "0:40 $ten:40 6000:40" ] || fail "layouts at steps (step:objects) '$steps', expected '0:40 $ten:40 6000:40'"
# and it is the layout of that moment: collected objects were put back elsewhere
moved=$(awk -F, -v s="$ten" 'NR > 1 { k = $3; if ($2 == 0) p[k] = $5 "," $6; else if ($2 == s && $5 "," $6 != p[k]) n++ }
  END { print n + 0 }' "$tmp/run/objects.csv")
[ "$moved" -gt 0 ] || fail "the layout at step $ten is the start layout again"
echo "[H] layout ($moved objects moved): 40 objects at step 0, at step $ten (10 of each kind met) and at the end"

# [S]: also at the encounters that end the before and learning phases; a finished after phase ends
# the trial, a cut-short one leaves its layout at the cap
for cap in 100000 1500; do
  "$bin" run "$repo/experiments/graspable-pegs.toml" --trials 1 --quiet --set experiment.measure_encounters=2 \
    --set experiment.learning_encounters=3 --set experiment.max_steps=$cap --out "$tmp/s$cap" > /dev/null || true
  want=$(expected "$tmp/s$cap" large small 3)
  steps=$(layouts "$tmp/s$cap")
  [ "$(wc -w <<< "$want")" -ge 3 ] || fail "the [S] run (max_steps $cap) changed phase less than once: '$want'"
  [ "$steps" = "$want" ] || fail "[S] layouts (max_steps $cap) at steps '$steps', expected '$want'"
  echo "[S] layout, max_steps $cap: $steps ($(awk -F, 'NR == 2 { print $4 }' "$tmp/s$cap/trials.csv"))"
done
