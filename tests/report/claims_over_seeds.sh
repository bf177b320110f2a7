#!/usr/bin/env bash
# scripts/claims-over-seeds.sh on the golden [H] case: the run of its own seed (11) is the golden
# run; claims.csv has one row per claim and seed, agreeing with each report.md; a second call
# re-runs nothing; bad seeds and bad --set values exit 2 with the message; scripts/compare-claims.sh
# reads the folder back (per-claim means and counts, totals).
# Arguments: BIN SOURCE_DIR
set -euo pipefail
bin=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
script="$src/scripts/claims-over-seeds.sh"
exp="$src/tests/golden/h-short/experiment.toml"
export CATEGORIZE=$bin OUT=$tmp/out
"$script" "$exp" "11 12" > "$tmp/stdout" 2> "$tmp/stderr" || fail "exit $?: $(cat "$tmp/stderr")"
cmp -s "$src/tests/golden/h-short/expected/encounters.csv" "$tmp/out/seed-11/encounters.csv" ||
  fail "seed 11 is not the golden run"
grep -q '^seed = 12 ' "$tmp/out/seed-12/config.toml" || fail "seed-12 was not run with base seed 12"
cmp -s "$tmp/out/seed-11/encounters.csv" "$tmp/out/seed-12/encounters.csv" && fail "seeds 11 and 12 gave the same run"
[ "$(head -1 "$tmp/out/claims.csv")" = "seed,figure,claim,measured,holds" ] || fail "claims.csv header"
[ "$(wc -l < "$tmp/out/claims.csv")" -eq 29 ] || fail "claims.csv: $(wc -l < "$tmp/out/claims.csv") lines, not 1 + 2 x 14"
for s in 11 12; do
  held=$(grep -c '| yes |$' "$tmp/out/seed-$s/report/report.md" || true)
  grep -qx "seed $s: $held of 14 claims hold" "$tmp/stdout" || fail "seed $s: expected $held held; got: $(cat "$tmp/stdout")"
  [ "$(grep -c "^$s,.*,yes$" "$tmp/out/claims.csv" || true)" -eq "$held" ] || fail "claims.csv disagrees with seed $s's report"
done
grep -q '^11,Fig 10,"final matched reentrant weights (V1H1, V9H9, H1V1, H9V9) >= 2x the crossed ones","' "$tmp/out/claims.csv" ||
  fail "a claim with commas is not one quoted CSV field"
grep -qE '^  [0-2] of 2  Fig 7  first 5 plain encounters explored >= 90 %$' "$tmp/stdout" || fail "per-claim summary"
# a second call reports again and re-runs nothing
before=$(stat -c %.9Y "$tmp"/out/seed-12/trials/*/result.csv)
"$script" "$exp" "11 12" > "$tmp/stdout2" 2>/dev/null || fail "second call exit $?"
[ "$(stat -c %.9Y "$tmp"/out/seed-12/trials/*/result.csv)" = "$before" ] || fail "the second call re-ran seed 12"
cmp -s "$tmp/stdout" "$tmp/stdout2" || fail "the second call printed something else"
# bad input
rc=0; msg=$("$script" "$exp" "11 x" 2>&1) || rc=$?
[ $rc -eq 2 ] && [ "$msg" = '"x" is not a seed (a non-negative integer)' ] || fail "bad seed: exit $rc, $msg"
rc=0; msg=$(OUT=$tmp/bad "$script" "$exp" "11" --set model.beta=3 2>&1) || rc=$?
[ $rc -eq 2 ] || fail "bad --set: exit $rc"
grep -qx -- '--set #1: model.beta: 3 is out of range (allowed: a number (0, 1))' <<< "$msg" || fail "bad --set: $msg"
# scripts/compare-claims.sh on the same folder twice: per-claim means and counts, totals
cmpout=$("$src/scripts/compare-claims.sh" "$tmp/out" "$tmp/out/") || fail "compare-claims exit $?"
total=$(grep -c ',yes$' "$tmp/out/claims.csv" || true)
grep -qE "^claims held +$total of 28 +$total of 28$" <<< "$cmpout" || fail "compare-claims totals: $cmpout"
mean5=$(awk -F'","' '/first 5 plain/ { split($2, m, " "); s += m[1]; n++ } END { printf "%.3f", s / n }' "$tmp/out/claims.csv")
held5=$(grep -c 'first 5 plain.*,yes$' "$tmp/out/claims.csv" || true)
grep -qE "^Fig 7 first 5 plain encounters explored >= 90 % +$mean5 +$held5/2 +$mean5 +$held5/2 *$" <<< "$cmpout" ||
  fail "compare-claims: Fig 7 first 5 should read $mean5 $held5/2: $cmpout"
failed=$(cat "$tmp"/out/seed-*/trials.csv | awk -F, '$4 != "ok" && $4 != "status"' | wc -l)
grep -qE "^trials failed \(e.g. at the step cap\) +$failed of [0-9]+ +$failed of [0-9]+$" <<< "$cmpout" ||
  fail "compare-claims failed trials: $cmpout"
rc=0; msg=$("$src/scripts/compare-claims.sh" "$tmp/nothing" 2>&1) || rc=$?
[ $rc -eq 2 ] && [ "$msg" = "$tmp/nothing: no claims.csv (a folder of scripts/claims-over-seeds.sh)" ] ||
  fail "compare-claims on a missing folder: exit $rc, $msg"
echo "claims over seeds: ok"
