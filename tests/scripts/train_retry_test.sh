#!/usr/bin/env bash
# A game that fails is played again from its start: the opponent's start command fails the
# first time it is run (as a team that falls over would), and train.sh plays the game again
# with the same seed and vectors; the series ends with its one game, counted once. With
# --retries 0 the same failure stops the run with exit 1 and commits nothing. The opponent's
# command is told the game's online-coach port (FUZZBALL_OLCOACH_PORT).
#   train_retry_test.sh SOURCE_DIR BIN_DIR
set -uo pipefail
src=${1:?source dir} bin=${2:?bin dir}
. "$src/tests/scripts/lib.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/fuzzball-retry-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
cat >"$tmp/flaky.sh" <<SH
#!/usr/bin/env bash
# Fails once (no marker yet), then plays as the baseline team. Notes the online coach's
# port it was given beside its arguments (-h HOST -p PORT).
echo "\${FUZZBALL_OLCOACH_PORT:-unset} \$*" >"$tmp/ports"
[ -e "$tmp/marker" ] || { touch "$tmp/marker"; echo "flaky team: falling over" >&2; exit 1; }
exec "$src/scripts/start.sh" -t Flaky --config "\$FLAKY_CONFIG" "\$@"
SH
chmod +x "$tmp/flaky.sh"
sed -e 's/^decision: .*/decision: baseline/' -e "s|^formation: .*|formation: $src/config/formation.yaml|" "$src/config/team.yaml" >"$tmp/baseline.yaml"
run() { # OUT RETRIES
  FLAKY_CONFIG="$tmp/baseline.yaml" FUZZBALL_BIN_DIR="$bin" "$src/scripts/train.sh" --runs 1 --games 1 \
    --opponent "$tmp/flaky.sh" --out "$1" --seed 5 --kickoff-wait 60 --timeout 300 --retries "$2" \
    server::half_time=5 server::kick_off_wait=10
}

run "$tmp/once" 0 >"$tmp/once.log" 2>&1 && { cat "$tmp/once.log"; fail "--retries 0: a failed game did not stop the run"; }
[ -e "$tmp/once/runs/r1/done/g1" ] && fail "--retries 0: the failed game was committed"
grep -q 'playing it again' "$tmp/once.log" && fail "--retries 0 played the game again"

rm -f "$tmp/marker"
run "$tmp/again" 1 >"$tmp/again.log" 2>&1 || { cat "$tmp/again.log"; fail "the game was not played again"; }
grep -q 'run 1 game 1 failed (above); playing it again (2 of 2)' "$tmp/again.log" ||
  { cat "$tmp/again.log"; fail "no retry message"; }
[ -f "$tmp/again/runs/r1/done/g1/games.csv" ] || fail "the retried game was not committed"
rows=$(($(wc -l <"$tmp/again/games.csv") - 1))
((rows == 1)) || fail "games.csv has $rows games, expected 1"
read -r olcoach _ _ _ player_port <"$tmp/ports"
[ "$olcoach" = "$((player_port + 2))" ] ||
  fail "the opponent got FUZZBALL_OLCOACH_PORT=$olcoach for player port $player_port (want port + 2)"
echo "PASS: a failed game is played again once (--retries 1) and counted once; --retries 0 stops"
