#!/usr/bin/env bash
# A seeded short game over UDP, played twice with the real binaries, gives the same game log
# (docs/training.md, Determinism): fuzzball-server in synch mode with --seed and
# --wait-for-players 22, our learned team (scripts/start.sh, learning on, fresh vectors)
# against the scripted baseline (fuzzball-scripted-team) or against itself.
#   determinism_test.sh SOURCE_DIR BIN_DIR baseline|self [HALF_TIME]
# Only the result line (it carries the server's start time to the minute) is left out of
# the comparison.
set -uo pipefail
SRC=$1 BIN=$2 MODE=$3 HALF=${4:-15}
work=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -TERM -- "-$p" 2>/dev/null || kill -TERM "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }

sed -e 's/^decision: .*/decision: learned/' -e "s|^formation: .*|formation: $SRC/config/formation.yaml|" \
  "$SRC/config/team.yaml" >"$work/team.yaml"
cp "$SRC/config/learning.yaml" "$work/learning.yaml"

free_port() {
  python3 -c 'import socket
for p in range(21000, 60000, 3):
    try:
        ss = [socket.socket(socket.AF_INET, socket.SOCK_DGRAM) for _ in range(3)]
        for i, s in enumerate(ss): s.bind(("0.0.0.0", p + i))
        print(p); break
    except OSError:
        pass
    finally:
        for s in ss: s.close()'
}

# play N: one game into $work/game (the same folder each time: it is part of the logged
# parameters), its log copied to $work/gameN.rcg.
play() {
  local n=$1 port dir="$work/game" t
  port=$(free_port)
  rm -rf "$dir" "$work/vectors" "$work/vectors_self"; mkdir -p "$dir" "$work/vectors" "$work/vectors_self"
  setsid "$BIN/fuzzball-server" --seed 3 --wait-for-players 22 server::port="$port" \
    server::coach_port=$((port + 1)) server::olcoach_port=$((port + 2)) server::synch_mode=true \
    server::auto_mode=true server::half_time="$HALF" server::kick_off_wait=10 server::nr_extra_halfs=0 \
    server::penalty_shoot_outs=false server::game_logging=true server::game_log_dir="$dir" \
    server::game_log_fixed=true server::game_log_fixed_name=game server::text_logging=false \
    >"$work/server$n.out" 2>&1 &
  pids=("$!")
  for _ in $(seq 1 500); do
    grep -qi ":$(printf '%04X' "$port") " /proc/net/udp 2>/dev/null && break
    sleep 0.01
  done
  FUZZBALL_LEARNING=on FUZZBALL_VECTORS_DIR="$work/vectors" FUZZBALL_DECISIONS_DIR="" \
    FUZZBALL_LEARNING_CONFIG="$work/learning.yaml" FUZZBALL_BIN_DIR="$BIN" \
    setsid "$SRC/scripts/start.sh" -h 127.0.0.1 -p "$port" -t Fuzzball --config "$work/team.yaml" \
    >"$work/ours$n.out" 2>&1 &
  pids+=("$!")
  for _ in $(seq 1 1000); do  # our goalie first: Fuzzball plays on the left every time
    grep -q 'connected to .* as l 1 ' "$work/ours$n.out" 2>/dev/null && break
    sleep 0.01
  done
  if [ "$MODE" = self ]; then
    FUZZBALL_LEARNING=on FUZZBALL_VECTORS_DIR="$work/vectors_self" FUZZBALL_DECISIONS_DIR="" \
      FUZZBALL_LEARNING_CONFIG="$work/learning.yaml" FUZZBALL_BIN_DIR="$BIN" \
      setsid "$SRC/scripts/start.sh" -h 127.0.0.1 -p "$port" -t Self --config "$work/team.yaml" \
      >"$work/theirs$n.out" 2>&1 &
  else
    setsid "$BIN/fuzzball-scripted-team" -h 127.0.0.1 -p "$port" -t Baseline >"$work/theirs$n.out" 2>&1 &
  fi
  pids+=("$!")
  for ((t = 0; t < 1200; t++)); do kill -0 "${pids[0]}" 2>/dev/null || break; sleep 0.1; done
  kill -0 "${pids[0]}" 2>/dev/null && { tail "$work/server$n.out"; fail "game $n did not end within 120 s"; }
  for p in "${pids[@]:1}"; do
    for _ in $(seq 1 300); do kill -0 "$p" 2>/dev/null || break; sleep 0.02; done
  done
  grep -q 'players connected after' "$work/server$n.out" ||
    { cat "$work/server$n.out"; fail "game $n: not all 22 players connected within the server's wait"; }
  [ -s "$dir/game.rcg" ] || fail "game $n wrote no game log"
  grep -a -v '(result ' "$dir/game.rcg" >"$work/game$n.rcg"
  echo "game $n: $(grep -a -c '^(show ' "$work/game$n.rcg") shows, $(grep -a '^(team ' "$work/game$n.rcg" | tail -n 1)"
}

play 1
play 2
if ! cmp -s "$work/game1.rcg" "$work/game2.rcg"; then
  diff "$work/game1.rcg" "$work/game2.rcg" | head -n 6 | cut -c 1-300
  fail "two games with seed 3 ($MODE) differ (first difference above)"
fi
shows=$(grep -a -c '^(show ' "$work/game1.rcg")
((shows >= 19 * HALF)) || fail "only $shows shows: the game did not run"
echo "PASS: two seeded games against $MODE gave the same game log ($shows shows)"
