#!/usr/bin/env bash
# Killed with SIGKILL at random moments and started again, a run ends byte-identical to an
# uninterrupted one; a different configuration over the folder is refused; Ctrl-C exits 130.
source "$(dirname "$0")/lib.sh"
# max_steps 6000: a trial needs 1100-3700 steps for 12 plain encounters (3000 capped one of 6 in Dec)
longer=(--set experiment.stop_encounters=12 --set experiment.max_steps=6000 --trials 6 --jobs 2)
t0=$(date +%s%N)
"$bin" run "$here/short.toml" "${longer[@]}" --out "$tmp/whole" --quiet >/dev/null
whole_ms=$(( ($(date +%s%N) - t0) / 1000000 ))
RANDOM=$$
kills=0
for attempt in 1 2 3 4 5; do
  # kill at a random moment of what an uninterrupted run takes
  "$bin" run "$here/short.toml" "${longer[@]}" --out "$tmp/killed" --quiet >/dev/null 2>&1 &
  pid=$!
  sleep "$(awk -v ms=$whole_ms -v r=$RANDOM 'BEGIN { printf "%.3f", ms * (0.1 + 0.8 * r / 32768) / 1000 }')"
  if kill -9 $pid 2>/dev/null; then
    kills=$((kills + 1))
  elif [ $kills -eq 0 ]; then
    # finished before the kill (this run was faster than the timed one, e.g. less load):
    # start over with earlier kill moments
    rm -rf "$tmp/killed"
    whole_ms=$((whole_ms / 2))
  fi
  wait $pid 2>/dev/null || true
done
[ $kills -gt 0 ] || fail "no run was killed while running (whole run: ${whole_ms} ms)"
"$bin" run "$here/short.toml" "${longer[@]}" --out "$tmp/killed" --quiet >/dev/null
diff <(fingerprint "$tmp/whole") <(fingerprint "$tmp/killed") || fail "resumed run differs from the uninterrupted one"

# the same command once more: nothing is run, the folder (manifest timing included) stays as it was
before=$(cd "$tmp/whole" && find . -type f | LC_ALL=C sort | xargs sha256sum)
"$bin" run "$here/short.toml" "${longer[@]}" --out "$tmp/whole" > /dev/null 2> "$tmp/again.err" || fail "a finished run again should exit 0"
[ "$(cat "$tmp/again.err")" = "all 6 trials of $tmp/whole were already finished: nothing run (its manifest.json keeps the timing of the run that made them; another --out, or deleting the folder, runs them again)" ] ||
  fail "finished run again: $(cat "$tmp/again.err")"
[ "$(cd "$tmp/whole" && find . -type f | LC_ALL=C sort | xargs sha256sum)" = "$before" ] || fail "running a finished run again changed its folder"
grep -q '"trials_run": 6,' "$tmp/whole/manifest.json" || fail "manifest.json: no trials_run 6"

# a run resumed for its last trial: the timing block counts only that trial
for k in 0 1 2 3 4; do "$bin" run "$here/short.toml" "${longer[@]}" --trial $k --out "$tmp/part" --quiet >/dev/null; done
"$bin" run "$here/short.toml" "${longer[@]}" --out "$tmp/part" --quiet >/dev/null
steps5=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "steps") c = i } NR > 1 && $1 == 5 { print $c }' "$tmp/part/trials.csv")
[ -n "$steps5" ] || fail "trials.csv: no steps of trial 5"
grep -q '"trials_run": 1,' "$tmp/part/manifest.json" || fail "resumed manifest.json: no trials_run 1"
grep -q "\"simulated_seconds_run\": $(awk -v s="$steps5" 'BEGIN { printf "%.1f", s * 0.1 }')," "$tmp/part/manifest.json" ||
  fail "resumed manifest.json: simulated_seconds_run is not trial 5's $steps5 steps: $(grep simulated "$tmp/part/manifest.json")"

# another configuration over the same folder: refused, exit 2, nothing changed
before=$(fingerprint "$tmp/killed")
set +e
msg=$("$bin" run "$here/short.toml" "${longer[@]}" --set encounter.leave_distance=0.15 --out "$tmp/killed" --quiet 2>&1)
code=$?
set -e
[ $code -eq 2 ] || fail "a changed configuration should exit 2, got $code"
[ "$msg" = "$tmp/killed: holds a run of another configuration (its config.toml differs); add --fresh to discard it, or choose another --out" ] || fail "message: $msg"
[ "$(fingerprint "$tmp/killed")" = "$before" ] || fail "the refused run changed the folder"

# SIGINT: stops, keeps what finished, says how to resume, exits 130
"$bin" run "$here/short.toml" --trials 40 --set experiment.stop_encounters=40 --jobs 1 --out "$tmp/int" \
  > /dev/null 2> "$tmp/int.err" &
pid=$!
sleep 1
kill -INT $pid
set +e
wait $pid
code=$?
set -e
[ $code -eq 130 ] || fail "SIGINT should exit 130, got $code"
grep -q "run the same command again to resume" "$tmp/int.err" || fail "no resume hint: $(cat "$tmp/int.err")"
echo "resume: identical after $kills kills; a finished run is not run again; refusal and SIGINT as documented"

# a folder made by another build of the program is refused too (simulated by editing program.txt)
echo "categorize 0.0.0 (other, Release)" > "$tmp/killed/program.txt"
set +e
msg=$("$bin" run "$here/short.toml" "${longer[@]}" --out "$tmp/killed" --quiet 2>&1)
code=$?
set -e
[ $code -eq 2 ] || fail "another build's folder should exit 2, got $code"
[ "$msg" = "$tmp/killed: was made by another build (categorize 0.0.0 (other, Release)); add --fresh to run it again with this one, or choose another --out" ] || fail "message: $msg"
echo "resume: another build's folder refused"
