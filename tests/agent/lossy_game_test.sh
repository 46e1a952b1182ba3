#!/usr/bin/env bash
# A real-time game with our team behind tools/lossy_relay (LOSS of the datagrams dropped each
# way, 2 % duplicated, 5 % held back 5-30 ms so that later ones overtake them) against the
# scripted baseline, connected directly. The game must finish, no process may crash or hang,
# every process must be gone soon after the server; with `win` our team must also score more
# goals than the baseline. Real-time mode: in synch mode a lost (done) stalls the server by
# design. SEED seeds the server and the relay (default 3).
#   lossy_game_test.sh SOURCE_DIR BIN_DIR LOSS win|finish HALF_TIME_SECONDS [SEED]
set -euo pipefail
SRC=$1 BIN=$2 LOSS=$3 WANT=$4 HALF=$5 SEED=${6:-3}
work=$(mktemp -d)
pids=()
cleanup() {
  for c in $(pgrep -P "${start_pid:-0}" 2>/dev/null); do kill -KILL "$c" 2>/dev/null || true; done
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  for f in "$work"/*.err "$work"/*.log; do
    [ -s "$f" ] && { echo "--- $(basename "$f")"; tail -n 12 "$f"; }
  done
  exit 1
}

# Four free consecutive UDP ports: server player, trainer, online coach; the relay.
port=$(python3 - <<'PY'
import random, socket
for _ in range(200):
    p = random.randint(20000, 40000)
    socks = []
    try:
        for q in range(p, p + 4):
            s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM); s.bind(("127.0.0.1", q)); socks.append(s)
        print(p); break
    except OSError:
        pass
    finally:
        for s in socks: s.close()
PY
)
relay_port=$((port + 3))
port_open() { grep -qi ":$(printf '%04X' "$1") " /proc/net/udp; }
wait_port() { # PORT WHAT
  for _ in $(seq 1 100); do port_open "$1" && return 0; sleep 0.05; done
  fail "$2 did not open UDP port $1 within 5 s"
}

t_start=$(date +%s)
(cd "$work" && exec "$BIN/fuzzball-server" --seed "$SEED" server::port="$port" \
  server::coach_port=$((port + 1)) server::olcoach_port=$((port + 2)) server::synch_mode=false \
  server::auto_mode=true server::half_time="$HALF" server::kick_off_wait=20 \
  server::connect_wait=100 server::game_over_wait=10 server::nr_extra_halfs=0 \
  server::penalty_shoot_outs=false server::game_logging=true \
  server::game_log_dir="$work" server::text_logging=false >"$work/server.log" 2>&1) &
server_pid=$!
pids+=("$server_pid")
wait_port "$port" "the server"
python3 "$SRC/tools/lossy_relay/lossy_relay.py" --listen-port "$relay_port" --server-port "$port" \
  --loss "$LOSS" --dup 0.02 --reorder 0.05 --seed $((SEED + 8)) --max-seconds $((HALF * 2 + 90)) \
  --idle-seconds 20 --stats "$work/relay.json" 2>"$work/relay.err" &
relay_pid=$!
pids+=("$relay_pid")
wait_port "$relay_port" "the relay"
FUZZBALL_BIN_DIR="$BIN" "$SRC/scripts/start.sh" -h 127.0.0.1 -p "$relay_port" -t Fuzzball \
  >"$work/start.out" 2>"$work/start.err" &
start_pid=$!
pids+=("$start_pid")
"$BIN/fuzzball-scripted-team" -h 127.0.0.1 -p "$port" -t Baseline >"$work/baseline.log" 2>&1 &
baseline_pid=$!
pids+=("$baseline_pid")

# The game: 2 * HALF s of play plus the connections (our team at LOSS: up to ~30 s) and the
# waits; bounded.
limit=$((HALF * 2 + 75))
while kill -0 "$server_pid" 2>/dev/null; do
  (($(date +%s) - t_start <= limit)) || fail "the game did not end within $limit s"
  sleep 0.5
done
server_status=0
wait "$server_pid" || server_status=$?
((server_status == 0)) || fail "the server exited with status $server_status"
t_end=$(date +%s)

# Every client leaves: at time over, or (its time_over lost) after server_wait_seconds.
wait_s=$(awk '/^ *server_wait_seconds:/ { print $2 }' "$SRC/config/team.yaml")
for _ in $(seq 1 $(((wait_s + 3) * 10))); do
  kill -0 "$start_pid" 2>/dev/null || kill -0 "$baseline_pid" 2>/dev/null || break
  sleep 0.1
done
kill -0 "$start_pid" 2>/dev/null && fail "our team still runs $((wait_s + 3)) s after the server ended"
kill -0 "$baseline_pid" 2>/dev/null && fail "the baseline still runs $((wait_s + 3)) s after the server ended"
start_status=0
wait "$start_pid" || start_status=$?
baseline_status=0
wait "$baseline_pid" || baseline_status=$?
kill -TERM "$relay_pid" 2>/dev/null || true
wait "$relay_pid" || true

grep -q "11 players of Fuzzball connected" "$work/start.err" || fail "not all 11 players connected"
# Exit statuses: 0 (time over), 2 (the time_over message was lost, then the server went
# silent). Anything else (1, 3, a signal) is a failure.
bad=$(grep -o 'exited with status [0-9]*' "$work/start.err" | grep -v 'status 2$' || true)
[ -z "$bad" ] || fail "players of our team: $bad"
((start_status == 0 || start_status == 1)) || fail "start.sh exited with status $start_status"
((baseline_status == 0)) || fail "the baseline exited with status $baseline_status"
! grep -qiE 'segmentation|core dumped|terminate called|assert' "$work"/*.err "$work"/*.log ||
  fail "a process crashed"
silent=$(grep -c 'exited with status 2' "$work/start.err" || true)

rcg=$(ls "$work"/*.rcg 2>/dev/null | head -n 1)
[ -n "$rcg" ] || fail "no game log"
final=$(grep '^(team ' "$rcg" | tail -n 1)
read -r _ t lname rname lscore rscore _ <<<"${final//[()]/ }"
((t >= HALF * 20 - 10)) || fail "the game ended at cycle $t, expected $((HALF * 20))"
if [ "$lname" = Fuzzball ]; then us=$lscore them=$rscore; else us=$rscore them=$lscore; fi
stats=$(cat "$work/relay.json")
echo "loss $LOSS each way: Fuzzball $us - $them Baseline at cycle $t; game $((t_end - t_start)) s;" \
     "$silent players missed time_over; relay $stats"
python3 - "$work/relay.json" "$LOSS" "$HALF" <<'PY' || fail "the relay did not impair as asked"
import json, sys
s, loss, half = json.load(open(sys.argv[1])), float(sys.argv[2]), int(sys.argv[3])
for d in ("to_server", "to_client"):
    st = s[d]
    assert st["received"] > 40 * half, (d, st)  # 11 players, 20 * half cycles: far more
    share = st["dropped"] / st["received"]
    # Each datagram is dropped at random: 4 binomial standard deviations (0.03 was 2.3 at
    # 30% of 1,300 datagrams, and failed once in that many games).
    assert abs(share - loss) < 4.0 * (loss * (1.0 - loss) / st["received"]) ** 0.5 + 0.005, (d, share, loss)
PY
if [ "$WANT" = win ]; then
  "$BIN/fuzzball-rcg-stats" --team Fuzzball "$rcg" >"$work/stats.txt" || fail "fuzzball-rcg-stats failed"
  get() { awk -F= -v k="$1" '$1 == k { print $2 }' "$work/stats.txt"; }
  echo "rcg stats: shots $(get shots_for)-$(get shots_against), possession $(get possession)," \
       "ball in own third $(get ball_own_third), in theirs $(get ball_their_third)"
  ((us > them)) || fail "our team did not beat the baseline: $us - $them ($(tr '\n' ' ' <"$work/stats.txt"))"
  echo "our team won on goals"
fi
echo "PASS: loss $LOSS: the game finished ($us - $them), no crash, every process gone"
