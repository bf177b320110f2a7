#!/usr/bin/env bash
# Reports a copy of tests/report/fixture-M as PNG, then as SVG, then as PNG again: each time only
# that format's figures are left (a file of the user's is kept), every figure report.md links
# exists, and the OpenCV-drawn figures (Fig 6, [S] Fig 5) are SVG when asked for; [S] Fig 5 draws
# every group of trial 0 that has encounters, before learning too.
set -euo pipefail
source "$(dirname "$0")/common.sh"
out=$tmp/run/report
check() {  # format, other format
  local left linked
  left=$(cd "$out" && ls fig*."$2" 2>/dev/null || true)
  [ -z "$left" ] || fail "after --format $1, figures of the other format are left: $left"
  linked=$(sed -n 's/^!\[.*\](\(.*\))$/\1/p' "$out/report.md")
  [ -n "$linked" ] || fail "report.md links no figure"
  for f in $linked; do
    [ -f "$out/$f" ] || fail "report.md links $f, which does not exist"
    [ "${f##*.}" = "$1" ] || fail "after --format $1, report.md links $f"
  done
  [ -f "$out/notes.png" ] || fail "the report removed a file it does not own (notes.png)"
}
"$bin" report "$tmp/run" --quiet
echo "mine" > "$out/notes.png"
check png svg
"$bin" report "$tmp/run" --format svg --quiet
check svg png
figs=fig6
[ "$m" = s ] && figs="fig5 fig6"
for f in $figs; do
  head -c 5 "$out/$f.svg" | grep -q -e '^<?xml' -e '^<svg' || fail "$f.svg does not start as an SVG"
  grep -q '</svg>' "$out/$f.svg" || fail "$f.svg has no </svg>"
done
if [ "$m" = s ]; then
  # Fig 5 shows trial 0, each panel scaled to its own peak (viridis top #fde725), each encounter
  # relative to its own peak: the fixture's trial 0 has 5 of the 8 groups (no small-right before, no
  # small-right and no large-left after), and its before-learning peaks are ~1e-40 (random map), so raw means would
  # leave the before panels blank. Panel origins from fig5(): 10x10 cells of 14 px, pad 24 (164 px
  # apart), x from 20 (before) and 368 (after), y from 40.
  peaks=$(awk -F'"' '/<rect x=/ && /width="14"/ && /#fde725/ {
      x = $2; y = $4; col = x < 368 ? int((x - 20) / 164) : 2 + int((x - 368) / 164)
      print col "," int((y - 40) / 164) }' "$out/fig5.svg" | sort -u | tr '\n' ' ')
  [ "$peaks" = "0,0 0,1 1,1 2,0 3,1 " ] || fail "fig5.svg: panels holding their peak colour: '$peaks'"
fi
"$bin" report "$tmp/run" --quiet
check png svg
echo "report $m: png, svg, png again: only that format's figures, every linked figure exists"
