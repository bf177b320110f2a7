#!/usr/bin/env bash
# Shards (--shard K/N) merged with `categorize merge` equal a single-machine run byte for byte;
# merge refuses missing or duplicated trials and mixed configurations.
source "$(dirname "$0")/lib.sh"
"$bin" run "$here/short.toml" --jobs 2 --out "$tmp/single" --quiet >/dev/null
"$bin" run "$here/short.toml" --shard 0/3 --out "$tmp/s0" --quiet >/dev/null
"$bin" run "$here/short.toml" --shard 1/3 --out "$tmp/s1" --quiet >/dev/null
set +e
msg=$("$bin" merge "$tmp/m" "$tmp/s0" "$tmp/s1" 2>&1); code=$?
set -e
[ $code -eq 2 ] || fail "merge with a shard missing should exit 2, got $code"
[ "$msg" = "$tmp/m: trials missing from the shards: 2" ] || fail "message: $msg"
"$bin" run "$here/short.toml" --shard 2/3 --out "$tmp/s2" --quiet >/dev/null
set +e
msg=$("$bin" merge "$tmp/m" "$tmp/s0" "$tmp/s1" "$tmp/s2" "$tmp/s0" 2>&1); code=$?
set -e
[ $code -eq 2 ] || fail "merge with a duplicated shard should exit 2, got $code"
"$bin" run "$here/short.toml" --shard 2/3 --set encounter.leave_distance=0.15 --out "$tmp/other" --quiet >/dev/null
set +e
msg=$("$bin" merge "$tmp/m" "$tmp/s0" "$tmp/s1" "$tmp/other" 2>&1); code=$?
set -e
[ $code -eq 2 ] || fail "merge of two configurations should exit 2, got $code"
[ "$msg" = "$tmp/other: has another configuration than $tmp/s0" ] || fail "message: $msg"
"$bin" merge "$tmp/m" "$tmp/s0" "$tmp/s1" "$tmp/s2" >/dev/null
diff <(fingerprint "$tmp/single") <(fingerprint "$tmp/m") || fail "merged shards differ from the single run"
echo "shard: 3 shards merged equal the single run"
