#!/usr/bin/env bash
# Killed with SIGKILL at random moments and started again, a run ends byte-identical to an
# uninterrupted one; a different configuration over the folder is refused; Ctrl-C exits 130.
source "$(dirname "$0")/lib.sh"
"$bin" run "$here/short.toml" --jobs 2 --out "$tmp/whole" --quiet >/dev/null
RANDOM=$$
for attempt in 1 2 3 4; do
  "$bin" run "$here/short.toml" --jobs 2 --out "$tmp/killed" --quiet >/dev/null 2>&1 &
  pid=$!
  sleep "0.$((RANDOM % 9 + 1))"
  kill -9 $pid 2>/dev/null || true
  wait $pid 2>/dev/null || true
done
"$bin" run "$here/short.toml" --jobs 2 --out "$tmp/killed" --quiet >/dev/null
diff <(fingerprint "$tmp/whole") <(fingerprint "$tmp/killed") || fail "resumed run differs from the uninterrupted one"

# another configuration over the same folder: refused, exit 2, nothing changed
before=$(fingerprint "$tmp/killed")
set +e
msg=$("$bin" run "$here/short.toml" --set model.beta=0.6 --out "$tmp/killed" --quiet 2>&1)
code=$?
set -e
[ $code -eq 2 ] || fail "a changed configuration should exit 2, got $code"
[ "$msg" = "$tmp/killed: holds a run of another configuration (its config.toml differs); add --fresh to discard it, or choose another --out" ] || fail "message: $msg"
[ "$(fingerprint "$tmp/killed")" = "$before" ] || fail "the refused run changed the folder"

# SIGINT: stops, keeps what finished, says how to resume, exits 130
"$bin" run "$here/short.toml" --jobs 1 --out "$tmp/int" > /dev/null 2> "$tmp/int.err" &
pid=$!
sleep 1
kill -INT $pid
set +e
wait $pid
code=$?
set -e
[ $code -eq 130 ] || fail "SIGINT should exit 130, got $code"
grep -q "run the same command again to resume" "$tmp/int.err" || fail "no resume hint: $(cat "$tmp/int.err")"
echo "resume: identical after 4 kills; refusal and SIGINT as documented"
