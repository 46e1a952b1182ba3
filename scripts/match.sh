#!/usr/bin/env bash
# Plays one whole match on the embedded fuzzball-server (synch mode: as fast as the clients
# answer) and prints the final score and where the game log is.
#
#   scripts/match.sh [--opponent baseline|self|'COMMAND'] [--realtime] [--port N] [--seed N]
#                    [--config FILE] [--log-dir DIR] [--server PATH] [--timeout SECONDS]
#                    [server::NAME=VALUE ...]
#
#   --config    our team's configuration, as start.sh --config (default: the players'
#               search, docs/install.md: $XDG_CONFIG_HOME/fuzzball/team.yaml, else shipped).
#   --opponent  baseline (default): the scripted baseline team; self: a second Fuzzball;
#               'COMMAND': any team's start script, run with "-h HOST -p PORT" appended;
#               $FUZZBALL_OLCOACH_PORT holds the online coach's port (helios-base: -P).
#   --server    another rcssserver-compatible binary (e.g. a real rcssserver 19); it gets the
#               same server:: options (but not --seed, which only fuzzball-server knows).
#   server::NAME=VALUE arguments go to the server, e.g. server::half_time=60 for a short game.
# FUZZBALL_BIN_DIR: use the binaries in that folder (then nothing is built).
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

usage() { sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; }

opponent=baseline
realtime=0
port=6000
seed=""
config=""
log_dir="$ROOT/out/matches"
server_bin=""
timeout_s=3600
server_args=()
while (($#)); do
  case "$1" in
    --opponent) opponent=${2:?--opponent needs a value}; shift 2 ;;
    --realtime) realtime=1; shift ;;
    --port) port=${2:?--port needs a value}; shift 2 ;;
    --seed) seed=${2:?--seed needs a value}; shift 2 ;;
    --config) config=${2:?--config needs a file}; shift 2 ;;
    --log-dir) log_dir=${2:?--log-dir needs a value}; shift 2 ;;
    --server) server_bin=${2:?--server needs a value}; shift 2 ;;
    --timeout) timeout_s=${2:?--timeout needs a value}; shift 2 ;;
    server::*|player::*) server_args+=("$1"); shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "match.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

# FUZZBALL_BIN_DIR: binaries built elsewhere (as start.sh, train.sh), used as they are;
# otherwise setup.sh installs what is missing and builds this checkout into build/.
if [ -n "${FUZZBALL_BIN_DIR:-}" ]; then
  BIN=$FUZZBALL_BIN_DIR
  export FUZZBALL_BIN_DIR
else
  "$ROOT/scripts/setup.sh"
  BIN="$ROOT/build/bin"
fi
[ -n "$server_bin" ] || server_bin="$BIN/fuzzball-server"
if [ ! -x "$server_bin" ]; then
  echo "match.sh: server binary '$server_bin' not found or not executable" >&2
  exit 2
fi
mkdir -p "$log_dir"
log_dir=$(cd "$log_dir" && pwd)
run_dir=$(mktemp -d)

pids=()
cleanup() {
  local code=$?
  trap - EXIT INT TERM
  for pid in "${pids[@]}"; do
    kill -TERM -- "-$pid" 2>/dev/null || kill -TERM "$pid" 2>/dev/null || true
  done
  wait 2>/dev/null || true
  rm -rf "$run_dir"
  exit "$code"
}
trap cleanup EXIT
trap 'echo "match.sh: interrupted" >&2; exit 130' INT TERM

# Starts a command in its own process group (so that cleanup stops all of its children),
# its output in $run_dir/LOGNAME.log (shown when something fails).
start() { # LOGNAME COMMAND...
  local log="$run_dir/$1.log"
  shift
  setsid "$@" >"$log" 2>&1 &
  pids+=("$!")
}
show_logs() {
  for f in "$run_dir"/*.log "$run_dir/server.out"; do
    [ -s "$f" ] || continue
    echo "--- $(basename "$f") (last lines)" >&2
    tail -n 15 "$f" >&2
  done
}

port_busy() { # UDP port in use on this machine?
  local hex
  hex=$(printf '%04X' "$1")
  grep -qi ":$hex " /proc/net/udp /proc/net/udp6 2>/dev/null
}
for p in "$port" $((port + 1)) $((port + 2)); do
  if port_busy "$p"; then
    echo "match.sh: UDP port $p is in use (another server running?); choose --port N" >&2
    exit 2
  fi
done

synch=true
((realtime)) && synch=false
args=(server::port="$port" server::coach_port=$((port + 1)) server::olcoach_port=$((port + 2))
      server::synch_mode="$synch" server::auto_mode=true
      server::game_logging=true server::game_log_dir="$log_dir"
      server::text_logging=true server::text_log_dir="$log_dir"
      "${server_args[@]}")
own_server=0
[ "$server_bin" = "$BIN/fuzzball-server" ] && own_server=1
if [ -n "$seed" ]; then
  if ((own_server)); then args+=(--seed "$seed");
  else echo "match.sh: --seed is ignored by '$server_bin'" >&2; fi
fi
# fuzzball-server in synch mode, as train.sh: nothing is sent before all 22 players are
# connected, so a seeded game does not depend on when each one connected, and there is no
# 50 ms pause per step before kick-off.
((own_server && !realtime)) && args+=(--wait-for-players 22)
(cd "$run_dir" && exec setsid "$server_bin" "${args[@]}" >"$run_dir/server.out" 2>&1) &
server_pid=$!
pids+=("$server_pid")

for _ in $(seq 1 100); do port_busy "$port" && break; sleep 0.05; done
if ! port_busy "$port"; then
  cat "$run_dir/server.out" >&2
  echo "match.sh: the server did not open port $port" >&2
  exit 1
fi

# Our team: the Fuzzball players once they exist, the scripted team until then.
start_team() { # NAME
  if [ -x "$ROOT/scripts/start.sh" ] && [ -x "$BIN/fuzzball-player" ]; then
    start "$1" "$ROOT/scripts/start.sh" -h 127.0.0.1 -p "$port" -t "$1" ${config:+--config "$config"}
  else
    start "$1" "$BIN/fuzzball-scripted-team" -h 127.0.0.1 -p "$port" -t "$1"
  fi
}
start_team Fuzzball
# The first team to connect plays on the left: wait for our goalie (at most 10 s), so that
# the sides do not depend on the machine's load.
for _ in $(seq 1 1000); do
  [ -x "$BIN/fuzzball-player" ] || break   # the scripted team says nothing of the kind
  grep -q 'connected to .* as [lr] 1 ' "$run_dir/Fuzzball.log" 2>/dev/null && break
  kill -0 "${pids[1]}" 2>/dev/null || break
  sleep 0.01
done
case "$opponent" in
  baseline) start Baseline "$BIN/fuzzball-scripted-team" -h 127.0.0.1 -p "$port" -t Baseline ;;
  self) start_team Fuzzball2 ;;
  *) FUZZBALL_OLCOACH_PORT=$((port + 2)) start opponent bash -c "$opponent -h 127.0.0.1 -p $port" ;;
esac

echo "match.sh: playing (server log: $log_dir)..."
team_pids=("${pids[@]:1}")
elapsed=0
while kill -0 "$server_pid" 2>/dev/null; do
  sleep 1
  elapsed=$((elapsed + 1))
  # A team that gave up (no connection, refused init, crash) ends the match with its reason.
  for pid in "${team_pids[@]}"; do
    if ! kill -0 "$pid" 2>/dev/null; then
      code=0
      wait "$pid" || code=$?
      if ((code != 0)) && kill -0 "$server_pid" 2>/dev/null; then
        show_logs
        echo "match.sh: a team exited with status $code before the game ended" >&2
        exit 1
      fi
    fi
  done
  if ((elapsed >= timeout_s)); then
    show_logs
    echo "match.sh: the game did not end within $timeout_s s" >&2
    exit 1
  fi
done
wait "$server_pid" || { show_logs; echo "match.sh: server failed" >&2; exit 1; }

rcg=$(ls -t "$log_dir"/*.rcg "$log_dir"/*.rcg.gz 2>/dev/null | head -n 1 || true)
if [ -z "$rcg" ]; then
  echo "match.sh: no game log was written in $log_dir" >&2
  exit 1
fi
final=$( (zcat -f "$rcg" | grep '^(team ' | tail -n 1) || true)
read -r _ t lname rname lscore rscore _ <<<"${final//[()]/ }" || true
echo "Final score (cycle ${t:-?}): ${lname:-?} ${lscore:-?} - ${rscore:-?} ${rname:-?}"
echo "Game log: $rcg"
