#!/usr/bin/env bash
# Exit statuses users and scripts rely on: fuzzball-player with no server listening exits 1
# (ClientExit::NoServer) after its init retries, naming the address; scripts/start.sh then
# exits 1 saying no server answered; start.sh -n outside 1..11 exits 2; start.sh -n 3 starts
# exactly three players (goalie and two field players), who play a short synch-mode game to
# time over, and exits 0.
#   exit_status_test.sh SOURCE_DIR BIN_DIR
set -euo pipefail
SRC=$1 BIN=$2
work=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }
free_port() {
  python3 -c 'import socket; s=socket.socket(socket.AF_INET, socket.SOCK_DGRAM); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}
config=$work/team.yaml
sed -e "s|^formation: .*|formation: $SRC/config/formation.yaml|" "$SRC/config/team.yaml" >"$config"

# No server: the player and start.sh at once (each waits out the player's 12 s of retries).
silent=$(free_port)
"$BIN/fuzzball-player" -h 127.0.0.1 -p "$silent" -t Alone --config "$config" \
  >"$work/player.out" 2>"$work/player.err" &
player_pid=$!
pids+=("$player_pid")
FUZZBALL_BIN_DIR="$BIN" "$SRC/scripts/start.sh" -h 127.0.0.1 -p "$silent" -t Nobody \
  --config "$config" >"$work/nostart.out" 2>"$work/nostart.err" &
nostart_pid=$!
pids+=("$nostart_pid")

# -n outside 1..11: a usage error, nothing started.
for n in 0 12 three; do
  code=0
  FUZZBALL_BIN_DIR="$BIN" "$SRC/scripts/start.sh" -p 1 -n "$n" >/dev/null 2>"$work/n.err" || code=$?
  ((code == 2)) || fail "start.sh -n $n: exit status $code, expected 2"
  grep -q -- "-n must be 1..11" "$work/n.err" || fail "start.sh -n $n: no message naming -n"
done

# -n 3 against a server: a one-team game of 60 cycles, kicked off once the three are there.
port=$(free_port)
"$BIN/fuzzball-server" server::port="$port" server::coach_port=$((port + 1)) \
  server::olcoach_port=$((port + 2)) server::synch_mode=true server::auto_mode=true \
  server::connect_wait=10 server::half_time=3 server::nr_extra_halfs=0 \
  server::penalty_shoot_outs=false server::game_over_wait=5 server::game_logging=false \
  server::text_logging=false --wait-for-players 3 >"$work/server.out" 2>&1 &
server_pid=$!
pids+=("$server_pid")
code=0
FUZZBALL_BIN_DIR="$BIN" timeout 120 "$SRC/scripts/start.sh" -h 127.0.0.1 -p "$port" -t Three -n 3 \
  --config "$config" --log-dir "$work/three" >"$work/three.out" 2>"$work/three.err" || code=$?
((code == 0)) || { tail -n 20 "$work/three.err" "$work/server.out"; fail "start.sh -n 3: exit status $code, expected 0"; }
grep -q "3 players of Three connected" "$work/three.err" || fail "start.sh -n 3 did not report 3 players"
traces=$(ls "$work/three" | grep -c '^Three_[0-9][0-9]\.trace$' || true)
((traces == 3)) || fail "start.sh -n 3: $traces players played (trace files), expected 3"
for u in 01 02 03; do  # a line per decision: each was there for the game's 60 cycles
  cycles=$(awk '$1 ~ /^[0-9]+$/ && $1 > 0 { seen[$1] = 1 } END { print length(seen) }' "$work/three/Three_$u.trace")
  ((cycles >= 55)) || fail "player $u decided in $cycles game cycles, expected the game's 60"
done
wait "$server_pid" || fail "the server exited with status $?"

code=0
wait "$player_pid" || code=$?
((code == 1)) || { cat "$work/player.err"; fail "fuzzball-player with no server: exit status $code, expected 1"; }
grep -q "no answer from a server at 127.0.0.1:$silent" "$work/player.err" ||
  { cat "$work/player.err"; fail "the player did not name the address it tried"; }
code=0
wait "$nostart_pid" || code=$?
((code == 1)) || { cat "$work/nostart.err"; fail "start.sh with no server: exit status $code, expected 1"; }
grep -q "no server answered at 127.0.0.1:$silent" "$work/nostart.err" ||
  { cat "$work/nostart.err"; fail "start.sh did not say that no server answered"; }
echo "PASS: no server: player 1, start.sh 1; -n 0/12/three: 2; -n 3: three players, exit 0"
