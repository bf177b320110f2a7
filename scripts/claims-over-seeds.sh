#!/usr/bin/env bash
# Runs an experiment once per base seed and tabulates which of the paper's claims hold on each:
# one seed is one sample of the claims, and a change to the model is judged on several.
#
#   scripts/claims-over-seeds.sh EXPERIMENT "SEEDS" [--set KEY=VALUE ...]
#   e.g. scripts/claims-over-seeds.sh experiments/conductive-objects.toml "1 2 3 4 5"
#        scripts/claims-over-seeds.sh experiments/conductive-objects.toml "$(seq 11 20)" --set model.focus_floor=0.3
#
# Environment: CATEGORIZE (default build/categorize), OUT (default out/NAME-seeds, NAME the
# experiment file's name), JOBS (default: all cores), FRESH=1 (discard earlier runs in OUT).
# Writes OUT/seed-S/ (a run folder with its report/ each) and OUT/claims.csv
# (seed,figure,claim,measured,holds); prints the claims held per seed and the seeds per claim.
# An interrupted call resumes: finished seeds are reported again, not re-run (a run folder made
# by another build or configuration is refused, as by `categorize run`: use FRESH=1 or another OUT).
set -euo pipefail
[ $# -ge 2 ] || { sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
exp=$1 seeds=$2
shift 2
bin=${CATEGORIZE:-build/categorize}
[ -x "$bin" ] || { echo "$bin: not built (make build, or set CATEGORIZE)" >&2; exit 2; }
[ -f "$exp" ] || { echo "$exp: cannot read the file" >&2; exit 2; }
[ -n "${seeds//[[:space:]]/}" ] || { echo "no seeds given" >&2; exit 2; }
for s in $seeds; do
  [[ $s =~ ^[0-9]+$ ]] || { echo "\"$s\" is not a seed (a non-negative integer)" >&2; exit 2; }
done
out=${OUT:-out/$(basename "$exp" .toml)-seeds}
mkdir -p "$out"
args=(--quiet)
[ -n "${JOBS:-}" ] && args+=(--jobs "$JOBS")
[ "${FRESH:-0}" = 1 ] && args+=(--fresh)

tsv="$out/claims.tsv.part"
: > "$tsv"
for s in $seeds; do
  run="$out/seed-$s"
  echo "seed $s: $run" >&2
  rc=0
  "$bin" run "$exp" --seed "$s" --out "$run" "${args[@]}" "$@" >/dev/null || rc=$?
  [ $rc -eq 2 ] && exit 2  # bad input: the run said why
  "$bin" report "$run" --quiet
  # the claims table of report.md: | figure | claim | paper | measured | holds |
  awk -F' [|] ' -v OFS='\t' -v seed="$s" '/^[|] (Fig|Table) / {
      sub(/^[|] /, "", $1); print seed, $1, $2, $4, ($5 ~ /^yes/) ? "yes" : "no" }' "$run/report/report.md" >> "$tsv"
done

csv="$out/claims.csv"
awk -F'\t' 'BEGIN { print "seed,figure,claim,measured,holds" }
  { gsub(/"/, "\"\"", $3); gsub(/"/, "\"\"", $4); printf "%s,%s,\"%s\",\"%s\",%s\n", $1, $2, $3, $4, $5 }' "$tsv" > "$csv"
awk -F'\t' '{ n[$1]++; h[$1] += ($5 == "yes"); if (!($1 in seen)) { seen[$1] = 1; order[++ns] = $1 } }
  END { total = 0; all = 0
        for (i = 1; i <= ns; ++i) { s = order[i]; printf "seed %s: %d of %d claims hold\n", s, h[s], n[s]; total += h[s]; all += n[s] }
        printf "all %d seeds: %d of %d\n", ns, total, all }' "$tsv"
echo "seeds on which each claim holds:"
awk -F'\t' '{ k = $2 "  " $3; if (!(k in n)) order[++nk] = k; n[k]++; h[k] += ($5 == "yes") }
  END { for (i = 1; i <= nk; ++i) printf "  %d of %d  %s\n", h[order[i]], n[order[i]], order[i] }' "$tsv"
rm -f "$tsv"
echo "claims per seed and claim: $csv"
