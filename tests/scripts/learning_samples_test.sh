#!/usr/bin/env bash
# scripts/learning_samples.py on a hand-made decisions.csv: decisions per player and game
# (a player without any of an activity counts 0), the share without any, unresolved
# possessions left out, and a malformed row named by file and line.
#   learning_samples_test.sh SOURCE_DIR
set -uo pipefail
src=${1:?source dir}
. "$src/tests/scripts/lib.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/fuzzball-samples-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
# Player 2 passes twice in game 1 and once in game 2 and dribbles once; player 4
# dribbles once and has one unresolved shot. Pass: 2, 0, 1 in the three (game, player)
# pairs, one of three without; dribble 1, 1, 0; no shot counts.
cat >"$tmp/decisions.csv" <<'CSV'
run,game,cycle,unum,activity,candidate,value,outcome,reward
1,1,10,2,pass,3,0,teammate,10
1,1,40,2,pass,3,0,opponent,-30
1,1,90,2,dribble,1,0,self,4
1,1,95,4,dribble,2,0,self,4
1,1,99,4,shoot,0,0,unresolved,
1,2,20,2,pass,5,0,teammate,12
CSV
got=$(python3 "$src/scripts/learning_samples.py" "$tmp") || fail "exit $? on a good file"
expected="$tmp/decisions.csv: 1 run(s), 2 game(s), 5 rewarded decisions
activity,decisions_per_player_game,min,max,share_without
pass,1.0,0,2,0.33
dribble,0.7,0,1,0.33
shoot,0.0,0,0,1.00"
[ "$got" = "$expected" ] || fail "printed:
$got
expected:
$expected"
echo '1,x,30,2,pass,3,0,teammate,10' >>"$tmp/decisions.csv"
err=$(python3 "$src/scripts/learning_samples.py" "$tmp" 2>&1 >/dev/null); code=$?
((code == 1)) || fail "a malformed row: exit $code, expected 1"
[[ $err == *"decisions.csv: line 8: run, game and unum must be integers"* ]] || fail "message: $err"
echo "PASS: learning_samples.py counts the samples and names a malformed line"
