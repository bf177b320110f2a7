#!/usr/bin/env bash
# A trial that fails (here: hits the step cap) is recorded as failed with its reason, does not
# take the batch down, leaves the other trials' results unchanged, and the exit code says so.
source "$(dirname "$0")/lib.sh"
"$bin" run "$here/short.toml" --trials 6 --jobs 2 --out "$tmp/all" --quiet >/dev/null
# a cap between the trials' lengths: the shorter ones finish, the longer ones fail
cap=$(awk -F, 'NR > 1 { print $3 }' "$tmp/all/trials.csv" | sort -n | sed -n 3p)
longest=$(awk -F, 'NR > 1 { print $3 }' "$tmp/all/trials.csv" | sort -n | tail -1)
[ "$cap" -lt "$longest" ] || fail "all trials have the same length ($cap steps): cannot split them"
set +e
"$bin" run "$here/short.toml" --trials 6 --jobs 2 --set experiment.max_steps=$cap --out "$tmp/capped" --quiet > "$tmp/out"
code=$?
set -e
[ $code -eq 1 ] || fail "a failed trial should give exit code 1, got $code"
grep -q "trial(s) failed; see the status and reason columns" "$tmp/out" || fail "no failure summary: $(cat "$tmp/out")"
failed=$(grep -c ",failed,step cap $cap reached," "$tmp/capped/trials.csv" || true)
[ "$failed" -ge 1 ] || fail "no trial recorded as failed: $(cat "$tmp/capped/trials.csv")"
ok=$(awk -F, 'NR > 1 && $4 == "ok"' "$tmp/capped/trials.csv" | wc -l)
[ "$ok" -ge 3 ] || fail "the trials within the cap should be ok: $(cat "$tmp/capped/trials.csv")"
# the trials that finished are the same bytes as without the cap
for t in $(awk -F, 'NR > 1 && $4 == "ok" { printf "%06d\n", $1 }' "$tmp/capped/trials.csv"); do
  diff -r "$tmp/all/trials/$t" "$tmp/capped/trials/$t" || fail "trial $t changed under the cap"
done
for f in encounters.csv cumulative.csv sync.csv weights.csv manifest.json; do
  [ -s "$tmp/capped/$f" ] || fail "$f missing after a failed trial"
done
echo "isolation: $failed trial(s) failed at the cap of $cap steps, $ok unaffected"
