#!/usr/bin/env bash
# CI-sized end-to-end training: scripts/train.sh, 1 run x 2 short games on fuzzball-server,
# the baseline in game 1 and a frozen copy of the learners (self) in game 2 (--opponents).
# Checks that the vectors changed, the CSVs are complete, the PNGs exist and each game had
# its scheduled opponent. Then a player is given a bad vector file: the training must stop
# at once with an error naming that file and leave the committed vector files as they were.
# Fails (never skips) when whole games cannot run.
#   train_e2e_test.sh SOURCE_DIR BIN_DIR
set -uo pipefail
src=${1:?source dir} bin=${2:?bin dir}
. "$src/tests/scripts/lib.sh"
out=$(mktemp -d "${TMPDIR:-/tmp}/fuzzball-train-e2e-XXXXXX")
trap 'rm -rf "$out"' EXIT
cmd=(env FUZZBALL_BIN_DIR="$bin" "$src/scripts/train.sh" --runs 1 --games 2 --opponents baseline,self
     --out "$out" --seed 7 --kickoff-wait 20 --timeout 600 server::half_time=20 server::kick_off_wait=20)

"${cmd[@]}" || fail "train.sh exited with $?"
run="$out/runs/r1"
n=$(ls "$run"/vectors/player_*.yaml 2>/dev/null | wc -l)
((n == 10)) || fail "expected 10 vector files, found $n"
grep -h '^games:' "$run"/vectors/player_*.yaml | grep -qv 'games: 2' && fail "some player did not count 2 games"
grep -h 'updates:' "$run"/vectors/player_*.yaml | grep -qv 'updates: 0' || fail "no vector was ever updated"
head -n 1 "$out/decisions.csv" | grep -qx 'run,game,cycle,unum,activity,candidate,value,outcome,reward,pass_options,dribble_options,shoot_options,heuristic' ||
  fail "decisions.csv header"
awk -F, 'NR > 1 && (NF != 13 || ($13 != "0" && $13 != "1")) { bad = 1 } END { exit bad }' "$out/decisions.csv" ||
  fail "decisions.csv row widths (13 columns, the heuristic column 0 or 1: the shipped bonus is on)"
# The activity played had a candidate to play: its options count is at least 1.
awk -F, 'NR > 1 && (($5 == "pass" && $10 < 1) || ($5 == "dribble" && $11 < 1) || ($5 == "shoot" && $12 < 1)) { bad = 1 } END { exit bad }' \
  "$out/decisions.csv" || fail "a decision without a candidate of its activity"
for g in 1 2; do
  awk -F, -v g="$g" 'NR > 1 && $2 == g { found = 1 } END { exit !found }' "$out/decisions.csv" ||
    fail "no decisions recorded in game $g"
done
check_series "$out" 1 2
for p in reward.png goal_diff.png; do [ -s "$out/$p" ] || fail "$p missing"; done
for g in 1 2; do
  want=Baseline; ((g == 2)) && want=Self
  grep -a -m 1 '^(team ' "$run"/games/g$g/*.rcg | grep -q " $want " || fail "game $g was not played against $want"
done
echo "2 games trained, $(($(wc -l <"$out/decisions.csv") - 1)) decisions recorded, opponents Baseline then Self"

# A bad vector file: game 2 is replayed from the vectors after game 1, one of which is broken.
rm -rf "$run/done/g2"
good="$run/done/g1/vectors"
sed -i 's/^games: .*/games: [not, a, number]/' "$good/player_05.yaml"
sums=$(cd "$good" && sha256sum player_*.yaml)
start=$SECONDS
"${cmd[@]}" >"$out/bad.log" 2>&1 && { cat "$out/bad.log"; fail "train.sh went on with a bad vector file"; }
cat "$out/bad.log"
((SECONDS - start < 60)) || fail "train.sh took $((SECONDS - start)) s to stop on a bad vector file"
grep -q 'player_05.yaml' "$out/bad.log" || fail "the error does not name the bad vector file player_05.yaml"
grep -q 'playing it again' "$out/bad.log" && fail "a game with a refused vector file was played again (cannot help)"
grep -q "$good/player_05.yaml" "$out/bad.log" || fail "the error does not say where the bad file came from ($good)"
[ "$(cd "$good" && sha256sum player_*.yaml)" = "$sums" ] || fail "the committed vector files were changed"
[ -d "$run/done/g2" ] && fail "a game with a refused vector file was committed"
echo "PASS: 2 games trained; a bad vector file stopped the training with its name, the vector files untouched"
