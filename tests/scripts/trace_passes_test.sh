#!/usr/bin/env bash
# scripts/trace_passes.py on a hand-made game: number 2 passes to 3's feet (kept: 3 kicks
# next), then a through pass to 4 (the target 6 m ahead of where 2 believed him) that the
# opponent's number 5 takes while 4 never chases; a pass activity without a kick counted
# by the rcg is no pass. A folder without traces is an error that names it.
#   trace_passes_test.sh SOURCE_DIR
set -uo pipefail
src=${1:?source dir}
. "$src/tests/scripts/lib.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/fuzzball-passes-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
game=$tmp/game && mkdir -p "$game/traces"
# show T: ball, then our 2, 3, 4 and their 5 with kick counters K2 K3 K4 K5
show() {
  local t=$1 k2=$2 k3=$3 k4=$4 k5=$5
  p() { echo "((${1} ${2}) 0 0x1 ${3} ${4} 0 0 0 0 (v h 120) (fp 0 0) (s 8000 1 1 130600) (c ${5} 0 0 0 0 0 0 0 0 0 0 0))"; }
  echo "(show $t ((b) 0 0 0 0) $(p l 2 0 0 "$k2") $(p l 3 10 0 "$k3") $(p l 4 10 10 "$k4") $(p r 5 20 10 "$k5"))"
}
{
  echo "ULG5"
  show 10 0 0 0 0; show 11 1 0 0 0; show 12 1 0 0 0; show 13 1 0 0 0; show 14 1 1 0 0
  for t in 15 16 17 18 19; do show $t 1 1 0 0; done
  show 20 1 1 0 0; show 21 2 1 0 0; show 22 2 1 0 0; show 23 2 1 0 0; show 24 2 1 0 1
  for t in $(seq 25 40); do show $t 2 1 0 1; done
} >"$game/20261225000000-Fuzzball_0-vs-Other_0.rcg"
trace() {  # trace UNUM 'T ACTIVITY' ...
  local u=$1; shift
  { echo "# time mode activity ball_owner self_x self_y ball_x ball_y"
    for row in "$@"; do set -- $row; echo "$1 play_on $2 - 0 0 0 0"; done; } >"$game/traces/Fuzzball_0$u.trace"
  echo "# players" >"$game/traces/Fuzzball_0$u.players"
}
trace 2 '10 kick_pass@3,10.00,0.00' '20 kick_pass@4,16.00,10.00' '30 kick_pass@3,10.00,0.00'
printf '10 t 3 10 0 0 t 4 10 10 0\n20 t 3 10 0 0 t 4 10 10 0\n' >>"$game/traces/Fuzzball_02.players"
trace 3 '11 chase' '12 chase' '21 position'
trace 4 '21 position' '22 position'
out=$(python3 "$src/scripts/trace_passes.py" "$game") || fail "exit $?: $out"
grep -q '^passes: 2, kept 1 (50 %), receiver went 1 (50 %)$' <<<"$out" || fail "totals: $out"
grep -q '^to the receiver: 1, kept 1 (100 %), receiver went 1 (100 %)$' <<<"$out" || fail "plain: $out"
grep -q '^through: 1, kept 0 (0 %), receiver went 0 (0 %)$' <<<"$out" || fail "through: $out"
mkdir -p "$tmp/bare" && cp "$game"/*.rcg "$tmp/bare/"
python3 "$src/scripts/trace_passes.py" "$tmp/bare" 2>"$tmp/err" && fail "no traces accepted"
grep -q "bare/traces: no Fuzzball_NN.trace" "$tmp/err" || fail "error: $(cat "$tmp/err")"
echo "PASS"
