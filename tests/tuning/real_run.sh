#!/usr/bin/env bash
# A short real tuning run (3 evaluations of 2 trials): its best is no worse than its start,
# best.toml is a runnable experiment, and the same command gives the same tune.csv.
source "$(dirname "$0")/../support/script.sh"
exp=$arg2
args=(tune "$exp" --param model.beta=0.6:0.95 --param model.eta=0.005:0.1 --max-evals 3 --trials 2 --quiet
      --set experiment.stop_encounters=14 --set experiment.max_steps=8000)
"$bin" "${args[@]}" --out "$tmp/a" > "$tmp/a.out"
"$bin" "${args[@]}" --out "$tmp/b" > /dev/null
cut -d, -f1-4 "$tmp/a/tune.csv" > "$tmp/a.csv"
cut -d, -f1-4 "$tmp/b/tune.csv" > "$tmp/b.csv"
cmp "$tmp/a.csv" "$tmp/b.csv" || fail "tune.csv differs between two identical commands"
[ "$(head -1 "$tmp/a/tune.csv")" = "eval,model.beta,model.eta,objective,seconds" ] || fail "header: $(head -1 "$tmp/a/tune.csv")"
start=$(awk -F, 'NR == 2 { print $4 }' "$tmp/a/tune.csv")
best=$(awk -F, 'NR > 1 && (min == "" || $4 < min) { min = $4 } END { print min }' "$tmp/a/tune.csv")
awk -v s="$start" -v b="$best" 'BEGIN { exit !(b <= s) }' || fail "best $best is worse than start $start"
"$bin" validate "$tmp/a/best.toml" > /dev/null || fail "best.toml does not validate"
grep -q "best re-scored" "$tmp/a.out" || fail "no summary: $(cat "$tmp/a.out")"
echo "tune: start $start, best $best; tune.csv repeatable; best.toml valid"
