#!/usr/bin/env bash
# scripts/reward_over_time.py on a hand-made decisions.csv: per-bin means over runs, their
# 95% half-width, the bi-Laplace smoothing and a malformed row named by file and line.
#   reward_over_time_test.sh SOURCE_DIR
set -uo pipefail
src=${1:?source dir}
. "$src/tests/scripts/lib.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/fuzzball-rot-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
# Game 1, minute 0: run 1 has +10 and +20 (mean 15), run 2 has +5: mean 10; half-width
# t(1) * sqrt(50 / 2) = 12.706 * 5 = 63.53. Minute 1: run 1 alone, -30. Game 2, minute 0:
# run 2, +2; run 1's possession there is unresolved (no reward) and does not count.
cat >"$tmp/decisions.csv" <<'CSV'
run,game,cycle,unum,activity,candidate,value,outcome,reward
1,1,10,2,pass,3,20,teammate,10
1,1,500,2,dribble,1,20,self,20
2,1,30,4,dribble,2,20,self,5
1,1,700,5,shoot,0,20,opponent,-30
2,2,40,6,pass,7,20,teammate,2
1,2,50,6,pass,7,20,unresolved,
CSV
python3 "$src/scripts/reward_over_time.py" "$tmp" --iterations 1 || fail "exit $? on a good file"
# One iteration: the middle point becomes (10 + 2 * -30 + 2) / 4 = -12; the ends stay.
expected='game,cycle,t,runs,mean_reward,ci95,smoothed
1,0,0.0000,2,10.0000,63.5300,10.0000
1,600,0.1000,1,-30.0000,0.0000,-12.0000
2,0,1.0000,1,2.0000,0.0000,2.0000'
got=$(tr -d '\r' <"$tmp/reward_time.csv")
[ "$got" = "$expected" ] || fail "reward_time.csv:
$got
expected:
$expected"
cp "$tmp/reward_time.csv" "$tmp/good.csv"
echo '1,3,x,2,pass,3,20,teammate,1' >>"$tmp/decisions.csv"
python3 "$src/scripts/reward_over_time.py" "$tmp" 2>"$tmp/err"
rc=$?
((rc == 1)) || fail "exit $rc (expected 1) on a malformed row"
grep -q 'decisions.csv:8: ' "$tmp/err" || fail "error does not name the line: $(cat "$tmp/err")"
cmp -s "$tmp/reward_time.csv" "$tmp/good.csv" || fail "the previous reward_time.csv was overwritten"
echo "PASS"
