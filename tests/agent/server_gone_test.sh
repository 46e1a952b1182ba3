#!/usr/bin/env bash
# The server goes away: a learning player leaves after client.server_wait_seconds of silence
# (within one more second), with exit status 2, and has saved its vectors before leaving
# (a complete file, no temporary left over from the atomic write).
#   server_gone_test.sh SOURCE_DIR BIN_DIR
set -euo pipefail
SRC=$1 BIN=$2
work=$(mktemp -d)
server_pid="" player_pid=""
cleanup() {
  for p in $player_pid $server_pid; do kill -KILL "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; tail -n 5 "$work/server.log" "$work/player.err" 2>/dev/null; exit 1; }

wait_s=$(awk '/^ *server_wait_seconds:/ { print $2 }' "$SRC/config/team.yaml")
[[ "$wait_s" =~ ^[0-9]+$ ]] || fail "no client.server_wait_seconds in config/team.yaml"
sed -e 's/^decision: .*/decision: learned/' -e "s|^formation: .*|formation: $SRC/config/formation.yaml|" \
  "$SRC/config/team.yaml" >"$work/team.yaml"
cp "$SRC/config/learning.yaml" "$work/learning.yaml"
mkdir -p "$work/vectors"

port=$(python3 -c 'import socket; s=socket.socket(socket.AF_INET, socket.SOCK_DGRAM); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
"$BIN/fuzzball-server" server::port="$port" server::coach_port=$((port + 1)) \
  server::olcoach_port=$((port + 2)) server::synch_mode=false server::game_logging=false \
  server::text_logging=false >"$work/server.log" 2>&1 &
server_pid=$!
sleep 0.5

FUZZBALL_VECTORS_DIR="$work/vectors" "$BIN/fuzzball-player" -p "$port" -t Gone \
  --config "$work/team.yaml" --ready-file "$work/ready" >"$work/player.out" 2>"$work/player.err" &
player_pid=$!
for _ in $(seq 1 100); do [ -s "$work/ready" ] && break; sleep 0.05; done
[ -s "$work/ready" ] || fail "the player did not connect"
sleep 1  # ten cycles (real-time mode: sense_body every 100 ms, also before the kick-off)
[ -z "$(ls -A "$work/vectors")" ] || fail "vectors were written before the server went away"

kill -KILL "$server_pid"
wait "$server_pid" 2>/dev/null || true
server_pid=""
t0=$(date +%s.%N)
status=0
# The player must be gone by server_wait_seconds + 1; give it a little more to measure.
for _ in $(seq 1 $(((wait_s + 3) * 20))); do
  kill -0 "$player_pid" 2>/dev/null || break
  sleep 0.05
done
kill -0 "$player_pid" 2>/dev/null && fail "the player still runs $((wait_s + 3)) s after the server died"
wait "$player_pid" 2>/dev/null || status=$?
player_pid=""
elapsed=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
echo "the player left ${elapsed} s after the server died (server_wait_seconds: $wait_s), status $status"
awk -v e="$elapsed" -v w="$wait_s" 'BEGIN { exit !(e >= w - 0.5 && e <= w + 1.0) }' ||
  fail "left after $elapsed s, expected within [$wait_s - 0.5, $wait_s + 1]"
[ "$status" -eq 2 ] || fail "exit status $status, expected 2 (server silent)"
grep -q "has sent nothing for $wait_s s" "$work/player.err" || fail "no message naming the silence"
f="$work/vectors/player_01.yaml"
[ -s "$f" ] || fail "no vector file $f: the player did not save before leaving"
grep -q '^format: fuzzball-vectors/[0-9]' "$f" || fail "$f is not a vector file"
grep -q '^unum: 1$' "$f" || fail "$f does not name unum 1"
left=$(ls -A "$work/vectors" | grep -v '^player_01.yaml$' || true)
[ -z "$left" ] || fail "left over in the vectors folder (an unfinished atomic write?): $left"
echo "PASS: the player saved $(wc -c <"$f") bytes of vectors and left $elapsed s after the server"
