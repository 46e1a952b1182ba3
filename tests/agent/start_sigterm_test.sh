#!/usr/bin/env bash
# SIGTERM to scripts/start.sh: every process it started (the goalie and ten learning field
# players) saves and exits within 1 s, start.sh with them. The ten field players' vector
# files are complete afterwards (none existed before) and no temporary is left over.
#   start_sigterm_test.sh SOURCE_DIR BIN_DIR
set -euo pipefail
SRC=$1 BIN=$2
work=$(mktemp -d)
server_pid="" start_pid=""
cleanup() {
  [ -n "$start_pid" ] && kill -KILL "$start_pid" 2>/dev/null || true
  for p in ${team_pids:-}; do kill -KILL "$p" 2>/dev/null || true; done
  [ -n "$server_pid" ] && kill -KILL "$server_pid" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; tail -n 20 "$work/start.err" 2>/dev/null || true; exit 1; }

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

FUZZBALL_VECTORS_DIR="$work/vectors" FUZZBALL_BIN_DIR="$BIN" "$SRC/scripts/start.sh" \
  -p "$port" -t Term --config "$work/team.yaml" >"$work/start.out" 2>"$work/start.err" &
start_pid=$!
for _ in $(seq 1 600); do
  grep -q "players of Term connected" "$work/start.err" 2>/dev/null && break
  kill -0 "$start_pid" 2>/dev/null || fail "start.sh ended before the team was connected"
  sleep 0.05
done
grep -q "11 players of Term connected" "$work/start.err" || fail "the team did not connect"
team_pids=$(pgrep -P "$start_pid" | tr '\n' ' ')
n=$(wc -w <<<"$team_pids")
((n == 11)) || fail "start.sh has $n children, expected 11"
sleep 1  # a few cycles
[ -z "$(ls -A "$work/vectors")" ] || fail "vectors were written before the signal"

t0=$(date +%s.%N)
kill -TERM "$start_pid"
alive=""
for _ in $(seq 1 100); do  # up to 5 s, to measure
  alive=""
  for p in $start_pid $team_pids; do kill -0 "$p" 2>/dev/null && alive+="$p "; done
  [ -z "$alive" ] && break
  sleep 0.01
done
elapsed=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
[ -z "$alive" ] || fail "still running 5 s after SIGTERM: $alive"
status=0
wait "$start_pid" 2>/dev/null || status=$?
start_pid=""
echo "start.sh and its 11 players were gone ${elapsed} s after SIGTERM (start.sh status $status)"
awk -v e="$elapsed" 'BEGIN { exit !(e <= 1.0) }' || fail "took $elapsed s, expected at most 1 s"
((status == 143)) || fail "start.sh exit status $status, expected 143 (TERM)"
files=$(ls "$work/vectors")
for u in 02 03 04 05 06 07 08 09 10 11; do
  f="$work/vectors/player_$u.yaml"
  [ -s "$f" ] || fail "player $u saved no vectors ($f)"
  grep -q '^format: fuzzball-vectors/[0-9]' "$f" || fail "$f is not a vector file"
  grep -q "^unum: $((10#$u))\$" "$f" || fail "$f does not name unum $u"
done
extra=$(grep -v '^player_\(0[2-9]\|1[01]\)\.yaml$' <<<"$files" || true)
[ -z "$extra" ] || fail "unexpected files in the vectors folder (unfinished atomic writes?): $extra"
echo "PASS: SIGTERM to start.sh: all 11 processes saved and left in $elapsed s"
