#!/usr/bin/env bash
# Every output byte is the same whatever --jobs is (manifest timing aside).
source "$(dirname "$0")/lib.sh"
for j in 1 2 4; do
  "$bin" run "$here/short.toml" --jobs $j --out "$tmp/j$j" --quiet >/dev/null
  fingerprint "$tmp/j$j" > "$tmp/f$j"
done
cmp "$tmp/f1" "$tmp/f2" || fail "jobs 1 and 2 differ: $(diff "$tmp/f1" "$tmp/f2" | head -5)"
cmp "$tmp/f1" "$tmp/f4" || fail "jobs 1 and 4 differ: $(diff "$tmp/f1" "$tmp/f4" | head -5)"
[ "$(wc -l < "$tmp/j1/trials.csv")" -eq 5 ] || fail "trials.csv should have 4 rows"
# --trial K re-runs exactly that trial
"$bin" run "$here/short.toml" --trial 2 --out "$tmp/single" --quiet >/dev/null
diff -r "$tmp/j1/trials/000002" "$tmp/single/trials/000002" || fail "--trial 2 differs from the batch's trial 2"
echo "determinism: jobs 1, 2, 4 and --trial 2 identical"
