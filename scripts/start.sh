#!/usr/bin/env bash
# Starts the Fuzzball team against a running rcssserver-compatible server: the goalie first,
# then the field players (as helios-base's start.sh does).
#
#   scripts/start.sh [-h HOST] [-p PORT] [-t TEAM] [-n N] [--config FILE]
#                    [--log-dir DIR] [--debug] [--version V]
#
#   -h HOST       server host (default localhost)
#   -p PORT       server player port (default 6000)
#   -t TEAM       team name (default Fuzzball)
#   -n N          number of players to start, goalie included (1..11, default 11)
#   --config FILE team configuration (default config/team.yaml)
#   --log-dir DIR each player writes a per-cycle trace TEAM_NN.trace and its output there
#   --debug       debug logging; --version V protocol version 15..19 (default 19)
#
# Works from any directory. Ctrl-C (or TERM) stops every process it started. Exits 1 with a
# message when no server answers at HOST:PORT, otherwise when the players have left (time
# over) with 0 if all of them ended normally.
# FUZZBALL_BIN_DIR overrides the folder of the binaries (default: build/bin of this checkout).
set -uo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BIN=${FUZZBALL_BIN_DIR:-$ROOT/build/bin}

usage() { sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//'; }

host=localhost
port=6000
team=Fuzzball
count=11
config=""
log_dir=""
extra=()
while (($#)); do
  case "$1" in
    -h|--host) host=${2:?-h needs a host}; shift 2 ;;
    -p|--port) port=${2:?-p needs a port}; shift 2 ;;
    -t|--team) team=${2:?-t needs a name}; shift 2 ;;
    -n) count=${2:?-n needs a number}; shift 2 ;;
    --config) config=${2:?--config needs a file}; shift 2 ;;
    --log-dir) log_dir=${2:?--log-dir needs a folder}; shift 2 ;;
    --debug) extra+=(--debug); shift ;;
    --version) extra+=(--version "${2:?--version needs a number}"); shift 2 ;;
    --help) usage; exit 0 ;;
    *) echo "start.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
if ! [[ "$count" =~ ^[0-9]+$ ]] || ((count < 1 || count > 11)); then
  echo "start.sh: -n must be 1..11" >&2
  exit 2
fi
for b in fuzzball-goalie fuzzball-player; do
  if [ ! -x "$BIN/$b" ]; then
    echo "start.sh: $BIN/$b not found; build first (scripts/setup.sh)" >&2
    exit 2
  fi
done
if [ -n "$config" ]; then
  [ -f "$config" ] || { echo "start.sh: config file '$config' not found" >&2; exit 2; }
  config=$(cd "$(dirname "$config")" && pwd)/$(basename "$config")
  extra+=(--config "$config")
fi
if [ -n "$log_dir" ]; then
  mkdir -p "$log_dir" && log_dir=$(cd "$log_dir" && pwd)
  extra+=(--log-dir "$log_dir")
fi
run_dir=$(mktemp -d)

pids=()
stop_all() {
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  rm -rf "$run_dir"
}
on_signal() {
  trap - INT TERM
  echo "start.sh: stopping the team" >&2
  stop_all
  exit 130
}
trap on_signal INT TERM

# Starts one player and waits until it is connected (the server numbers players in
# connection order, so this keeps uniform numbers in start order). $1 = index, rest = command.
start_one() {
  local i=$1; shift
  local ready="$run_dir/ready_$i"
  if [ -n "$log_dir" ]; then
    "$@" -h "$host" -p "$port" -t "$team" --ready-file "$ready" "${extra[@]}" \
      >>"$log_dir/${team}_$(printf '%02d' "$i").out" 2>&1 &
  else
    "$@" -h "$host" -p "$port" -t "$team" --ready-file "$ready" "${extra[@]}" &
  fi
  local pid=$!
  pids+=("$pid")
  for _ in $(seq 1 200); do
    [ -s "$ready" ] && return 0
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.05
  done
  wait "$pid" 2>/dev/null
  return 1
}

if ! start_one 1 "$BIN/fuzzball-goalie"; then
  echo "start.sh: no server answered at $host:$port (UDP); start the server first" >&2
  stop_all
  exit 1
fi
for i in $(seq 2 "$count"); do
  if ! start_one "$i" "$BIN/fuzzball-player"; then
    echo "start.sh: player $i could not connect to $host:$port (team full or server gone)" >&2
    stop_all
    exit 1
  fi
done
echo "start.sh: $count players of $team connected to $host:$port" >&2

status=0
for pid in "${pids[@]}"; do
  wait "$pid" || status=1
done
rm -rf "$run_dir"
exit "$status"
