#!/usr/bin/env bash
# encounter.drop_switched: an encounter ended by a grip on another object is dropped, nothing
# else changes. Two [H] runs of 2 x 2500 steps (step cap, so both run the same steps), with the
# rule on and off: the rows of the run with it on are the other run's rows minus some, and
# every row it drops was booked `ignored` there.
source "$(dirname "$0")/../support/script.sh"
repo=$arg2
args=(run "$repo/experiments/default.toml" --trials 2 --jobs 2 --quiet --set experiment.max_steps=2500
      --set experiment.stop_encounters=1000)
"$bin" "${args[@]}" --out "$tmp/on" > /dev/null || true
"$bin" "${args[@]}" --set encounter.drop_switched=false --out "$tmp/off" > /dev/null || true
rows() { awk -F, 'NR > 1 { print $1 "," $5 "," $6 "," $7 "," $8 }' "$1/encounters.csv" | sort; }
rows "$tmp/on" > "$tmp/on.rows"
rows "$tmp/off" > "$tmp/off.rows"
[ -s "$tmp/on.rows" ] || fail "no encounters"
extra=$(comm -23 "$tmp/on.rows" "$tmp/off.rows" | wc -l)
[ "$extra" -eq 0 ] || fail "$extra rows with the rule on are not in the run with it off"
dropped=$(comm -13 "$tmp/on.rows" "$tmp/off.rows")
n=$(printf '%s' "$dropped" | grep -c . || true)
[ "$n" -gt 0 ] || fail "the rule dropped nothing in 5000 steps"
not_ignored=$(printf '%s\n' "$dropped" | awk -F, '$5 != "ignored"' | wc -l)
[ "$not_ignored" -eq 0 ] || fail "$not_ignored dropped rows were not ignored: $dropped"
echo "drop_switched: $n of $(wc -l < "$tmp/off.rows") encounters dropped, all of them ignored"
