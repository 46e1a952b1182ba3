#!/usr/bin/env bash
# CI-sized end-to-end training: scripts/train.sh, 1 run x 2 short games against the baseline
# on fuzzball-server. Checks that the vectors changed, the CSVs are complete and the PNGs
# exist. Exits 77 (CTest: skipped) with the reason while whole games cannot run yet.
#   train_e2e_test.sh SOURCE_DIR BIN_DIR
set -uo pipefail
src=${1:?source dir} bin=${2:?bin dir}
out=$(mktemp -d "${TMPDIR:-/tmp}/fuzzball-train-e2e-XXXXXX")
trap 'rm -rf "$out"' EXIT
port=$((20000 + ($$ % 3000) * 3))

FUZZBALL_BIN_DIR="$bin" "$src/scripts/train.sh" --runs 1 --games 2 --opponent baseline \
  --out "$out" --port "$port" --seed 7 --kickoff-wait 20 --timeout 600 server::half_time=20
rc=$?
if ((rc == 77)); then
  echo "SKIPPED: whole games do not run on fuzzball-server yet (see the message above)"
  exit 77
fi
((rc == 0)) || { echo "FAIL: train.sh exited with $rc"; exit 1; }

fail() { echo "FAIL: $*"; exit 1; }
# Vectors of the ten field players exist and were updated by play.
n=$(ls "$out"/vectors/player_*.yaml 2>/dev/null | wc -l)
((n == 10)) || fail "expected 10 vector files, found $n"
grep -h '^games:' "$out"/vectors/player_*.yaml | grep -qv 'games: 2' && fail "some player did not count 2 games"
grep -h 'updates:' "$out"/vectors/player_*.yaml | grep -qv 'updates: 0' || fail "no vector was ever updated"
# decisions.csv: header + rows of 9 fields, both games present; games.csv: 2 rows of 13.
head -n 1 "$out/decisions.csv" | grep -qx 'run,game,cycle,unum,activity,candidate,value,outcome,reward' ||
  fail "decisions.csv header"
awk -F, 'NR > 1 && NF != 9 { bad = 1 } END { exit bad }' "$out/decisions.csv" || fail "decisions.csv row widths"
for g in 1 2; do
  awk -F, -v g="$g" 'NR > 1 && $2 == g { found = 1 } END { exit !found }' "$out/decisions.csv" ||
    fail "no decisions recorded in game $g"
done
rows=$(tail -n +2 "$out/games.csv" | wc -l)
((rows == 2)) || fail "games.csv has $rows rows, expected 2"
awk -F, 'NR > 1 && (NF != 13 || $13 == "") { bad = 1 } END { exit bad }' "$out/games.csv" || fail "games.csv rows"
for p in reward.png goal_diff.png; do [ -s "$out/$p" ] || fail "$p missing"; done
echo "PASS: 2 games trained, $(($(wc -l <"$out/decisions.csv") - 1)) decisions recorded"
