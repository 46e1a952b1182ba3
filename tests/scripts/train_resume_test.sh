#!/usr/bin/env bash
# Resume after kill -9 of a whole local campaign: scripts/train.sh --jobs 2, 2 runs x 2 short
# games; every script process of the campaign is killed with SIGKILL in the middle of a
# game. The games it had started must stop by themselves (parent-death signal), and the same
# command must then finish the campaign: every game once, the games committed before the
# kill unchanged, none lost or counted twice.
#   train_resume_test.sh SOURCE_DIR BIN_DIR
set -uo pipefail
src=${1:?source dir} bin=${2:?bin dir}
. "$src/tests/scripts/lib.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/fuzzball-resume-XXXXXX")
trap 'kill -9 $(tree_of "${top:-0}") 2>/dev/null; rm -rf "$tmp"' EXIT
out="$tmp/series"
cmd=(env FUZZBALL_BIN_DIR="$bin" "$src/scripts/train.sh" --runs 2 --games 2 --jobs 2 --out "$out"
     --seed 11 --kickoff-wait 30 --timeout 300 server::half_time=10 server::kick_off_wait=10)

"${cmd[@]}" >"$tmp/first.log" 2>&1 &
top=$!
# The kill comes once a game is committed, in the middle of a later one.
for _ in $(seq 1 1500); do ls "$out"/runs/r*/done/g1/games.csv >/dev/null 2>&1 && break; sleep 0.1; done
game=$(wait_mid_game "$out" 150 g2) || { cat "$tmp/first.log"; fail "no game got under way within 150 s"; }
# SIGKILL to every script of the campaign at once (train.sh, GNU parallel, the run workers,
# start.sh); the servers and players are left to the parent-death signal.
scripts=$(ps -o pid=,comm= -p "$(tree_of "$top" | paste -sd, -)" | awk '$2 !~ /^fuzzball-/ { print $1 }')
kill -9 $scripts 2>/dev/null
wait "$top" 2>/dev/null
echo "killed the campaign while $game was playing"
expect_no_procs "$tmp" 15
g=${game##*/g}
[ -d "${game%/games/*}/done/g$g" ] && fail "the game $game was committed although it was cut off"
before=$(cat "$out"/runs/r*/done/g*/games.csv 2>/dev/null | sort)
nbefore=$(grep -c . <<<"$before")
[ -z "$before" ] && nbefore=0
((nbefore >= 1 && nbefore < 4)) || fail "$nbefore of 4 games were committed before the kill (expected 1 to 3)"

"${cmd[@]}" >"$tmp/second.log" 2>&1 || { cat "$tmp/second.log"; fail "the resumed campaign failed"; }
cat "$tmp/second.log"
grep -q 'continuing after game\|run(s) to play' "$tmp/second.log" || fail "the second command did not resume"
check_series "$out" 2 2
# What was committed before the kill is still there, byte for byte (nothing replayed).
while read -r row; do
  [ -z "$row" ] || grep -qxF "$row" <(tail -n +2 "$out/games.csv") || fail "game row lost or changed by the resume: $row"
done <<<"$before"
played=$(grep -c 'game [12]/2: Fuzzball' "$tmp/second.log")
((played == 4 - nbefore)) || fail "the resume played $played games, expected $((4 - nbefore))"
echo "PASS: killed with $nbefore/4 games done; the resume played the other $played, none lost or doubled"
