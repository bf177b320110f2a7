#!/usr/bin/env bash
# --quiet prints no progress; without it, a non-terminal gets progress lines on stderr.
source "$(dirname "$0")/lib.sh"
"$bin" run "$here/short.toml" --trials 1 --out "$tmp/q" --quiet > /dev/null 2> "$tmp/q.err"
[ ! -s "$tmp/q.err" ] || fail "--quiet printed: $(cat "$tmp/q.err")"
"$bin" run "$here/short.toml" --trials 1 --out "$tmp/v" > "$tmp/v.out" 2> /dev/null
grep -q "outputs in $tmp/v/" "$tmp/v.out" || fail "no summary on stdout: $(cat "$tmp/v.out")"
echo "quiet: no progress output with --quiet"
