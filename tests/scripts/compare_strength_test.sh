#!/usr/bin/env bash
# scripts/compare_strength.py on hand-made games.csv files: the exact Mann-Whitney p of
# fully separated series (2 of the 70 splits of 4 + 4 games are as extreme), of identical
# ones (1), with ties (midranks), pairs of series (a permutation within each pair), and a
# malformed row named by file and line.
#   compare_strength_test.sh SOURCE_DIR
set -uo pipefail
src=${1:?source dir}
. "$src/tests/scripts/lib.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/fuzzball-cmp-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
games() {  # games FILE GA... : one row per goals-against value, no goal for us
  local f=$1; shift
  echo "game,seed,log,us,them,side,cycles,goals_for,goals_against" >"$f"
  local i=1
  for ga in "$@"; do echo "$i,,x.rcg,Fuzzball,Other,l,6000,0,$ga" >>"$f"; i=$((i + 1)); done
}
games "$tmp/a.csv" 10 11 12 13
games "$tmp/b.csv" 1 2 3 4
out=$(python3 "$src/scripts/compare_strength.py" "$tmp/a.csv" "$tmp/b.csv") || fail "exit $? on good files"
grep -q 'difference of the means -9.00; Mann-Whitney U = 0, two-sided p = 0.029' <<<"$out" || fail "separated: $out"
out=$(python3 "$src/scripts/compare_strength.py" "$tmp/a.csv" "$tmp/a.csv") || fail "exit $?"
grep -q 'U = 8, two-sided p = 1.000' <<<"$out" || fail "identical: $out"
# Ties across the series: goal differences c = {-1, -2, -2}, d = {-2, -3, -3}; midranks
# 6, 4, 4 | 4, 1.5, 1.5, U = 8; of the 20 splits 6 lie as far from the centre 4.5 (rank sums
# 14 three ways, 7 three ways).
games "$tmp/c.csv" 1 2 2
games "$tmp/d.csv" 2 3 3
out=$(python3 "$src/scripts/compare_strength.py" "$tmp/c.csv" "$tmp/d.csv" --markdown) || fail "exit $?"
grep -q '| -1.67 +- 1.43 (3) | -2.67 +- 1.43 (3) | +1.00 | 0.300 |' <<<"$out" || fail "ties: $out"
# Pairs of series: two fully separated pairs leave 2 of the 70 x 70 shuffles as far out
# (p = 0.0004, about 20 of 50,000 draws); a pair of one series with itself differs by 0.
out=$(python3 "$src/scripts/compare_strength.py" "$tmp/a.csv" "$tmp/b.csv" "$tmp/a.csv" "$tmp/b.csv") || fail "exit $? on pairs"
grep -q 'difference of the means over 2 pairs -9.00; permutation within each pair, two-sided p = 0.00[01]' <<<"$out" ||
  fail "pairs: $out"
out=$(python3 "$src/scripts/compare_strength.py" "$tmp/a.csv" "$tmp/a.csv" "$tmp/a.csv" "$tmp/b.csv") || fail "exit $?"
grep -q 'a.csv - .*a.csv: +0.00 (4 and 4 games)' <<<"$out" || fail "a pair with itself: $out"
grep -q 'over 2 pairs -4.50' <<<"$out" || fail "mixed pairs: $out"
python3 "$src/scripts/compare_strength.py" "$tmp/a.csv" "$tmp/b.csv" "$tmp/a.csv" 2>"$tmp/err"
(($? == 1)) || fail "an odd number of files is not refused"
echo '5,,x.rcg,Fuzzball,Other,l,6000,0,many' >>"$tmp/b.csv"
python3 "$src/scripts/compare_strength.py" "$tmp/a.csv" "$tmp/b.csv" 2>"$tmp/err"
rc=$?
((rc == 1)) || fail "exit $rc (expected 1) on a malformed row"
grep -q 'b.csv:6: ' "$tmp/err" || fail "error does not name the line: $(cat "$tmp/err")"
echo "PASS"
