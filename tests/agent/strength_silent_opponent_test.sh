#!/usr/bin/env bash
# scripts/strength.sh against an opponent that leaves at time over without (bye) (the scripted
# team with --no-bye, as helios-base's players leave): the server would wait out 20 silent
# cycles for it; the script closes it a second after our team has left (SIGINT), and the
# game still counts, its log complete.
set -euo pipefail
BIN=${1:?usage: strength_silent_opponent_test.sh BIN_DIR}
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "strength_silent_opponent_test: $*" >&2; exit 1; }
"$ROOT/scripts/strength.sh" --opponent "$BIN/fuzzball-scripted-team --no-bye -t Silent" --games 1 \
  --seed 3 --bin-dir "$BIN" --out "$out/run" --port 7200 --no-heatmap --timeout 500 \
  server::half_time=10 >"$out/strength.txt"
server_log="$out/run/game_1/server.out"
grep -q "signal 2: closing the logs" "$server_log" || fail "the server was not closed: $(tail -n 3 "$server_log")"
if grep -q "incomplete cycles in a row" "$server_log"; then fail "the server waited out the silent team"; fi
ls "$out"/run/game_1/*-vs-*.rcg >/dev/null 2>&1 || fail "no complete game log in $out/run/game_1"
[ "$(wc -l <"$out/run/games.csv")" -eq 2 ] || fail "games.csv should have a header and one row"
grep -q "Silent" "$out/run/games.csv" || fail "the row is not against the silent team"
echo "strength_silent_opponent_test: ok"
