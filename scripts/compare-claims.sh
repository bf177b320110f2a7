#!/usr/bin/env bash
# Compares folders written by scripts/claims-over-seeds.sh, e.g. the defaults against a variant:
# per claim, the mean over seeds of its measured number and on how many seeds it holds; then the
# claims held and the trials that failed (e.g. at the step cap) of each folder.
#
#   scripts/compare-claims.sh FOLDER [FOLDER ...]
#   e.g. scripts/compare-claims.sh out/defaults-seeds out/variant-seeds
#
# The measured number is the ratio for "a -> b (Nx)" (N), the end value for "a -> b", the ratio
# for "a vs b" (a / b), else the first number (a mean, or a percentage).
set -euo pipefail
[ $# -ge 1 ] || { sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
for d in "$@"; do
  [ -f "$d/claims.csv" ] || { echo "$d: no claims.csv (a folder of scripts/claims-over-seeds.sh)" >&2; exit 2; }
done
for d in "$@"; do
  # claims.csv rows: seed,figure,"claim","measured",holds
  awk -v dir="$d" 'NR > 1 {
      split($0, q, "\",\"")
      head = q[1]; sub(/^[^,]*,/, "", head); fig = head; sub(/,.*/, "", fig); claim = head; sub(/^[^,]*,"/, "", claim)
      m = q[2]; holds = m; sub(/.*",/, "", holds); sub(/",[a-z]*$/, "", m)
      if (match(m, /\([0-9.]+x\)/)) v = substr(m, RSTART + 1, RLENGTH - 3) + 0
      else if (index(m, " vs ")) { split(m, ab, " vs "); b = ab[2] + 0; v = b ? ab[1] / b : 0 }
      else if (index(m, " -> ")) { split(m, ab, " -> "); v = ab[2] + 0 }
      else { match(m, /-?[0-9]+(\.[0-9]+)?/); v = RSTART ? substr(m, RSTART, RLENGTH) + 0 : 0 }
      printf "%s\t%s %s\t%s\t%d\n", dir, fig, substr(claim, 1, 56), v, holds == "yes" }' "$d/claims.csv"
done | awk -F'\t' -v dirs="$(printf '%s\034' "$@")" '
  { k = $2; if (!(k in seen)) { seen[k] = 1; order[++nk] = k }
    sum[$1, k] += $3; n[$1, k]++; held[$1, k] += $4; total[$1] += $4; all[$1]++ }
  END {
    nd = split(dirs, d, "\034") - 1
    printf "%-60s", "claim"
    for (j = 1; j <= nd; ++j) { name = d[j]; sub(/\/$/, "", name); sub(/.*\//, "", name); printf "%24s", substr(name, 1, 23) }
    printf "\n"
    for (i = 1; i <= nk; ++i) {
      printf "%-60s", order[i]
      for (j = 1; j <= nd; ++j) {
        c = n[d[j], order[i]]
        if (c) printf "%14.3f %3d/%-4d", sum[d[j], order[i]] / c, held[d[j], order[i]], c
        else printf "%24s", "-"
      }
      printf "\n"
    }
    printf "%-60s", "claims held"
    for (j = 1; j <= nd; ++j) printf "%24s", total[d[j]] " of " all[d[j]]
    printf "\n"
  }'
printf "%-60s" "trials failed (e.g. at the step cap)"
for d in "$@"; do
  failed=0 trials=0
  for t in "$d"/seed-*/trials.csv; do
    [ -f "$t" ] || continue
    failed=$((failed + $(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "status") c = i } NR > 1 && $c != "ok"' "$t" | wc -l)))
    trials=$((trials + $(tail -n +2 "$t" | wc -l)))
  done
  printf "%24s" "$failed of $trials"
done
printf "\n"
