#!/usr/bin/env bash
# A short game on fuzzball-server (synch mode, server::half_time=10: 200 cycles) of our team
# with its online coach against the scripted baseline. From the rcg: the game ran to its
# end; our goalie kept type 0; our ten field players have ten different types (pt_max 1),
# not the server's automatic 1..10; the forwards' types are the fastest of ours and the
# central midfielders' hold the most stamina speed, by the player_type lines of the log.
set -euo pipefail
BIN=${1:?usage: coach_game_test.sh BIN_DIR}
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
work=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -TERM -- "-$p" 2>/dev/null || kill -TERM "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "coach_game_test: FAIL: $*" >&2; for f in "$work"/*.out; do echo "--- $f" >&2; tail -n 20 "$f" >&2; done; exit 1; }
for b in fuzzball-server fuzzball-player fuzzball-goalie fuzzball-coach fuzzball-scripted-team; do
  [ -x "$BIN/$b" ] || { echo "coach_game_test: FAIL: $BIN/$b not built" >&2; exit 1; }
done

# A free base port in 7300..7399 (three in a row: player, trainer, online coach).
port=""
for p in $(seq 7300 3 7396); do
  busy=0
  for q in $p $((p + 1)) $((p + 2)); do
    grep -qi ":$(printf '%04X' "$q") " /proc/net/udp /proc/net/udp6 2>/dev/null && busy=1
  done
  ((busy)) || { port=$p; break; }
done
[ -n "$port" ] || fail "no free UDP ports in 7300..7399"

setsid "$BIN/fuzzball-server" --seed 7 --wait-for-players 22 server::port="$port" \
  server::coach_port=$((port + 1)) server::olcoach_port=$((port + 2)) server::synch_mode=true \
  server::auto_mode=true server::half_time=10 server::kick_off_wait=20 server::nr_extra_halfs=0 \
  server::penalty_shoot_outs=false server::game_logging=true server::game_log_dir="$work" \
  server::game_log_fixed=true server::game_log_fixed_name=game server::text_logging=false \
  >"$work/server.out" 2>&1 &
pids+=("$!")
for _ in $(seq 1 500); do
  grep -qi ":$(printf '%04X' "$port") " /proc/net/udp 2>/dev/null && break
  sleep 0.01
done
FUZZBALL_BIN_DIR="$BIN" setsid "$ROOT/scripts/start.sh" --coach -h 127.0.0.1 -p "$port" -t Fuzzball \
  >"$work/ours.out" 2>&1 &
pids+=("$!")
ours=$!
for _ in $(seq 1 1000); do  # our goalie first: Fuzzball plays on the left
  grep -q 'connected to .* as l 1 ' "$work/ours.out" 2>/dev/null && break
  sleep 0.01
done
setsid "$BIN/fuzzball-scripted-team" -h 127.0.0.1 -p "$port" -t Baseline >"$work/theirs.out" 2>&1 &
pids+=("$!")
for ((t = 0; t < 900; t++)); do kill -0 "${pids[0]}" 2>/dev/null || break; sleep 0.1; done
kill -0 "${pids[0]}" 2>/dev/null && fail "the game did not end within 90 s"
code=0
for _ in $(seq 1 300); do kill -0 "$ours" 2>/dev/null || break; sleep 0.02; done
wait "$ours" || code=$?
((code == 0)) || fail "start.sh exited $code (every player and the coach should end with 0)"
grep -q 'Fuzzball connected to .* as l 0' "$work/ours.out" || fail "the coach did not connect"
[ -s "$work/game.rcg" ] || fail "no game log"

python3 - "$work/game.rcg" <<'PY' || fail "the rcg check failed"
import re, sys
types, shows = {}, []
for line in open(sys.argv[1], errors="replace"):
    if line.startswith("(player_type "):
        f = dict(re.findall(r"\((\w+) ([-\d.e]+)\)", line))
        types[int(f["id"])] = {k: float(v) for k, v in f.items()}
    elif line.startswith("(show "):
        shows.append(line)
assert len(types) >= 11, "player types in the log: %d" % len(types)
last = shows[-1]
time = int(last.split()[1])
assert time >= 200, "the game stopped at cycle %d" % time
ours = {int(u): int(t) for u, t in re.findall(r"\(\(l (\d+)\) (\d+) ", last)}
assert sorted(ours) == list(range(1, 12)), "our players at the end: %s" % sorted(ours)
print("our types at cycle %d: %s" % (time, ours))
assert ours[1] == 0, "the goalie has type %d, not the default" % ours[1]
field = [ours[u] for u in range(2, 12)]
assert len(set(field)) == 10, "two field players share a type (pt_max 1): %s" % field
assert field != list(range(1, 11)), "the server's automatic types 1..10: the coach changed nothing"
def speed(t):
    p = types[t]
    return min(p["player_speed_max"], 100 * p["dash_power_rate"] * p["effort_max"] / (1 - p["player_decay"]))
def stamina(t):
    p = types[t]
    return min(p["player_speed_max"],
               min(100, p["stamina_inc_max"]) * p["dash_power_rate"] * p["effort_max"] / (1 - p["player_decay"]))
forwards, centre_backs = [ours[10], ours[11]], [ours[3], ours[4]]
centre_mids = [ours[7], ours[8]]
assert min(map(speed, forwards)) >= max(map(speed, centre_backs)) - 1e-9, \
    "forwards %s slower than centre backs %s" % (forwards, centre_backs)
assert min(map(stamina, centre_mids)) >= max(stamina(t) for t in centre_backs) - 1e-9, \
    "central midfielders %s hold less than the centre backs %s" % (centre_mids, centre_backs)
PY
echo "coach_game_test: ok"
