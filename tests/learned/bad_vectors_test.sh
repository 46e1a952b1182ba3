#!/usr/bin/env bash
# A learned player whose vector file is corrupt must not play on with another decision: it
# stops with exit status 3, names the file and the field, and leaves the file as it was.
#   bad_vectors_test.sh SOURCE_DIR BIN_DIR
set -euo pipefail
SRC=$1 BIN=$2
work=$(mktemp -d)
server_pid=""
cleanup() {
  [ -n "$server_pid" ] && kill "$server_pid" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

sed -e 's/^decision: .*/decision: learned/' -e "s|^formation: .*|formation: $SRC/config/formation.yaml|" \
  "$SRC/config/team.yaml" >"$work/team.yaml"
cp "$SRC/config/learning.yaml" "$work/learning.yaml"
mkdir -p "$work/vectors"
# The first player to connect is number 1.
printf 'format: fuzzball-vectors/1\nteam: Fuzzball\nunum: 1\ngames: many\nactivities: {}\n' \
  >"$work/vectors/player_01.yaml"
cp "$work/vectors/player_01.yaml" "$work/original.yaml"

port=$(python3 -c 'import socket; s=socket.socket(socket.AF_INET, socket.SOCK_DGRAM); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
"$BIN/fuzzball-server" server::port="$port" server::coach_port=$((port + 1)) \
  server::olcoach_port=$((port + 2)) server::synch_mode=true server::game_logging=false \
  server::text_logging=false >"$work/server.log" 2>&1 &
server_pid=$!
sleep 0.5

status=0
FUZZBALL_VECTORS_DIR="$work/vectors" timeout 20 "$BIN/fuzzball-player" -p "$port" -t Bad \
  --config "$work/team.yaml" >"$work/player.out" 2>"$work/player.err" || status=$?
cat "$work/player.err"
fail() { echo "FAIL: $*"; exit 1; }
[ "$status" -eq 3 ] || fail "exit status $status, expected 3 (setup failed)"
grep -q "player_01.yaml" "$work/player.err" || fail "the error does not name the vector file"
grep -q "games" "$work/player.err" || fail "the error does not name the field"
cmp -s "$work/vectors/player_01.yaml" "$work/original.yaml" || fail "the vector file was changed"
echo "PASS: a corrupt vector file stops the player (status 3) and is left untouched"
