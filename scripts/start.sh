#!/usr/bin/env bash
# Starts the Fuzzball team against a running rcssserver-compatible server: the goalie first,
# then the ten field players at once (each takes the role of the number the server gives it),
# and, with --coach, the online coach (fuzzball-coach: heterogeneous player types by role).
#
#   scripts/start.sh [-h HOST] [-p PORT] [-t TEAM] [-n N] [--config FILE]
#                    [--log-dir DIR] [--debug] [--version V] [--coach] [--coach-port P]
#                    [--goalie-ready FILE] [--after FILE]
#
#   -h HOST       server host (default localhost)
#   -p PORT       server player port (default 6000)
#   -t TEAM       team name (default Fuzzball)
#   -n N          number of players to start, goalie included (1..11, default 11)
#   --config FILE team configuration (default: $XDG_CONFIG_HOME/fuzzball/team.yaml, else the
#                 shipped one; docs/install.md)
#   --log-dir DIR each player writes a per-cycle trace TEAM_NN.trace and its output there
#   --debug       debug logging; --version V protocol version 15..19 (default 19)
#   --coach       start the online coach too (or FUZZBALL_COACH=1; --no-coach: without it,
#                 the default: seeded games with the coach are not yet reproducible)
#   --coach-port P the server's online-coach port (default $FUZZBALL_OLCOACH_PORT, else
#                 PORT+2 as rcssserver's olcoach_port)
#   --goalie-ready FILE  the goalie writes 'SIDE UNUM' to FILE once connected
#   --after FILE  connect nobody before FILE is written (at most 30 s): two teams started
#                 at once keep their order (the first to connect plays on the left)
#
# Works from any directory. Ctrl-C (or TERM) stops every process it started: each saves its
# learned vectors and leaves at once. Each player sends its init again while no reply comes
# (12 s); a field player that still does not connect is started again, up to 3 times, and
# one that still fails is left out while the others play. Exits 1 with a message when no
# server answers at HOST:PORT (the goalie, or two field players, cannot connect),
# otherwise when the players have left (time over) with 0 if all of them ended normally;
# each one that did not is named with its exit status. A coach that cannot connect is left
# out too (exit 1 at the end); one with a bad configuration stops the team.
# FUZZBALL_BIN_DIR overrides the folder of the binaries (default: build/bin of this checkout).
set -uo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BIN=${FUZZBALL_BIN_DIR:-$ROOT/build/bin}

usage() { awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "$0"; }

host=localhost
port=6000
team=Fuzzball
count=11
config=""
log_dir=""
coach=${FUZZBALL_COACH:-0}
coach_port=""
debug=0
goalie_ready=""
after=""
extra=()
while (($#)); do
  case "$1" in
    -h|--host) host=${2:?-h needs a host}; shift 2 ;;
    -p|--port) port=${2:?-p needs a port}; shift 2 ;;
    -t|--team) team=${2:?-t needs a name}; shift 2 ;;
    -n) count=${2:?-n needs a number}; shift 2 ;;
    --config) config=${2:?--config needs a file}; shift 2 ;;
    --log-dir) log_dir=${2:?--log-dir needs a folder}; shift 2 ;;
    --debug) extra+=(--debug); debug=1; shift ;;
    --coach-port) coach_port=${2:?--coach-port needs a port}; shift 2 ;;
    --coach) coach=1; shift ;;
    --no-coach) coach=0; shift ;;
    --goalie-ready) goalie_ready=${2:?--goalie-ready needs a file}; shift 2 ;;
    --after) after=${2:?--after needs a file}; shift 2 ;;
    --version) extra+=(--version "${2:?--version needs a number}"); shift 2 ;;
    --help) usage; exit 0 ;;
    *) echo "start.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
if ! [[ "$count" =~ ^[0-9]+$ ]] || ((count < 1 || count > 11)); then
  echo "start.sh: -n must be 1..11" >&2
  exit 2
fi
coach_port=${coach_port:-${FUZZBALL_OLCOACH_PORT:-$((port + 2))}}
binaries=(fuzzball-goalie fuzzball-player)
((coach)) && binaries+=(fuzzball-coach)
for b in "${binaries[@]}"; do
  if [ ! -x "$BIN/$b" ]; then
    echo "start.sh: $BIN/$b not found; build first (scripts/setup.sh)" >&2
    exit 2
  fi
done
if [ -n "$config" ]; then
  [ -f "$config" ] || { echo "start.sh: config file '$config' not found" >&2; exit 2; }
  [[ $config == /* ]] || config=$PWD/$config
else
  # The players' own search (the user's XDG folder, the installed share folder, the source
  # tree) picks the file once, so that all eleven read the same one; it names where it looked.
  config=$("$BIN/fuzzball-player" --which-config) ||
    { echo "start.sh: no team configuration found (see above); pass --config FILE" >&2; exit 2; }
fi
extra+=(--config "$config")
if [ -n "$log_dir" ]; then
  mkdir -p "$log_dir" && log_dir=$(cd "$log_dir" && pwd)
  extra+=(--log-dir "$log_dir")
fi
run_dir=$(mktemp -d)
# The team's start-up polls; forks cost 10-40 ms each on a loaded machine and compete with
# the starting players, so the polling uses builtins only. nap: a sleep without a process
# (a read that times out on a pipe nobody writes to).
exec {nap_fd}<> <(:)
nap() { read -r -t "$1" -u "$nap_fd" _ || true; }

pids=()    # connected players
names=()   # their start index, for the messages
starting=""  # the players being connected
stop_all() {
  # Every process gets TERM at once (each saves and leaves by itself), then we wait for all.
  for pid in "${pids[@]}" $starting; do kill -TERM "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}" $starting; do wait "$pid" 2>/dev/null || true; done
  rm -rf "$run_dir"
}
on_signal() {
  trap - INT TERM
  echo "start.sh: stopping the team" >&2
  stop_all
  exit "$1"
}
trap 'on_signal 130' INT
trap 'on_signal 143' TERM

# Starts player $1 (rest = command) in the background; its pid goes to launched[$1].
declare -A launched=() began=() tries=() readyfile=() gate=()
goalie_ready_file=${goalie_ready:-$run_dir/ready_1}
launch() {
  local i=$1; shift
  local ready="$run_dir/ready_$i"
  ((i == 1)) && ready=$goalie_ready_file
  [ ! -e "$ready" ] || rm -f "$ready"
  if [ -n "$log_dir" ]; then
    "$@" -h "$host" -p "$port" -t "$team" --ready-file "$ready" "${extra[@]}" \
      >>"$log_dir/${team}_$(printf '%02d' "$i").out" 2>&1 &
  else
    "$@" -h "$host" -p "$port" -t "$team" --ready-file "$ready" "${extra[@]}" &
  fi
  launched[$i]=$!
  readyfile[$i]=$ready
  began[$i]=$SECONDS
  tries[$i]=$(( ${tries[$i]:-0} + 1 ))
  starting+=" $!"
}
unstarting() { starting=" $starting "; starting=${starting/ $1 / }; }

# Connects the players $3.. (start indices) with command $2, all at once: the server numbers
# each team's players in the order their inits arrive, and every field player takes the role
# of the number it gets, so only the goalie (which must be 1) is connected before the others.
# A player that does not connect within 15 s (it gives up itself after 12 s of init retries)
# is started again, up to $1 attempts in all. Sets failed (indices that never connected) and
# returns 3 when a player cannot be built (retrying cannot help).
failed=()
connect_all() {
  local attempts=$1 cmd=$2; shift 2
  local i pid code waiting=("$@")
  failed=()
  for i in "${waiting[@]}"; do [ -n "${launched[$i]:-}" ] || launch "$i" "$cmd"; done
  while ((${#waiting[@]})); do
    local still=()
    for i in "${waiting[@]}"; do
      pid=${launched[$i]}
      if [ -s "${readyfile[$i]}" ]; then
        pids+=("$pid"); names+=("$i"); unstarting "$pid"
        continue
      fi
      # A player started with --after FILE waits for FILE: its 15 s start when FILE is there.
      if [ -n "${gate[$i]:-}" ] && [ ! -s "${gate[$i]}" ] && kill -0 "$pid" 2>/dev/null; then
        began[$i]=$SECONDS; still+=("$i"); continue
      fi
      if kill -0 "$pid" 2>/dev/null && ((SECONDS - ${began[$i]} < 15)); then
        still+=("$i"); continue
      fi
      kill -TERM "$pid" 2>/dev/null
      code=0
      wait "$pid" 2>/dev/null || code=$?
      unstarting "$pid"
      ((code == 3)) && { failed+=("$i"); return 3; }
      if ((${tries[$i]} < attempts)); then
        echo "start.sh: player $i did not connect (exit status $code); starting it again" >&2
        launch "$i" "$cmd"; still+=("$i")
      else
        failed+=("$i")
      fi
    done
    waiting=("${still[@]}")
    ((${#waiting[@]})) && nap 0.02
  done
  return 0
}

# The online coach starts once the goalie is on the field (the server refuses a coach for a
# team it does not know), so that it is there before the kick-off; it waits for the field
# players itself. await_coach waits until 15 s after its start for it to connect (it gives
# up itself after 12 s of init retries): 0 when connected, else its exit status (3: bad
# config).
coach_pid=""
coach_began=0
launch_coach() {
  local args=(-h "$host" -p "$coach_port" -t "$team" --ready-file "$run_dir/ready_coach")
  [ -n "$config" ] && args+=(--config "$config")
  ((debug)) && args+=(--debug)
  if [ -n "$log_dir" ]; then
    "$BIN/fuzzball-coach" "${args[@]}" >>"$log_dir/${team}_coach.out" 2>&1 &
  else
    "$BIN/fuzzball-coach" "${args[@]}" &
  fi
  coach_pid=$!
  coach_began=$SECONDS
  starting+=" $coach_pid"
}
await_coach() {
  local code=0
  while ! [ -s "$run_dir/ready_coach" ]; do
    if ! kill -0 "$coach_pid" 2>/dev/null || ((SECONDS - coach_began >= 15)); then
      kill -TERM "$coach_pid" 2>/dev/null
      wait "$coach_pid" 2>/dev/null || code=$?
      unstarting "$coach_pid"
      return $((code == 0 ? 1 : code))
    fi
    sleep 0.02
  done
  pids+=("$coach_pid"); names+=("coach"); unstarting "$coach_pid"
  return 0
}

# All eleven processes start at once (their start-up overlaps) and wait before connecting:
# the goalie for --after FILE (if given), the field players for the goalie's ready file
# (fuzzball-player --after: it reads its configuration and sends its init only then).
if [ -n "$after" ]; then
  gate[1]=$after
  launch 1 "$BIN/fuzzball-goalie" --after "$after"
fi
for ((i = 2; i <= count; i++)); do
  gate[$i]=$goalie_ready_file
  launch "$i" "$BIN/fuzzball-player" --after "$goalie_ready_file"
done
code=0
connect_all 1 "$BIN/fuzzball-goalie" 1 || code=$?  # its failure means: no server
if ((code == 3)); then
  echo "start.sh: the goalie could not be set up (its message says why); stopping" >&2
  stop_all
  exit 1
elif ((${#failed[@]})); then
  echo "start.sh: no server answered at $host:$port (UDP); start the server first" >&2
  stop_all
  exit 1
fi
((coach)) && launch_coach
missing=0
if ((count > 1)); then
  code=0
  field=(); for ((i = 2; i <= count; i++)); do field+=("$i"); done
  connect_all 3 "$BIN/fuzzball-player" "${field[@]}" || code=$?
  if ((code == 3)); then
    echo "start.sh: player ${failed[-1]} could not be set up (its message says why); stopping the team" >&2
    stop_all
    exit 1
  fi
  missing=${#failed[@]}
  if ((missing >= 2)); then
    echo "start.sh: players ${failed[*]} could not connect to $host:$port (team full or server gone); stopping the team" >&2
    stop_all
    exit 1
  elif ((missing == 1)); then
    echo "start.sh: player ${failed[0]} could not connect to $host:$port in 3 attempts; the team plays without it" >&2
  fi
fi
echo "start.sh: $((count - missing)) players of $team connected to $host:$port" >&2
if ((coach)); then
  code=0
  await_coach || code=$?
  if ((code == 3)); then
    echo "start.sh: the coach could not be set up (its message says why); stopping the team" >&2
    stop_all
    exit 1
  elif ((code != 0)); then
    echo "start.sh: the coach could not connect to $host:$coach_port (exit status $code); the team plays without it" >&2
    missing=$((missing + 1))
  fi
fi

status=0
for k in "${!pids[@]}"; do
  code=0
  wait "${pids[$k]}" || code=$?
  if ((code != 0)); then
    if [ "${names[$k]}" = coach ]; then
      echo "start.sh: the coach exited with status $code" >&2
    else
      echo "start.sh: player ${names[$k]} exited with status $code" >&2
    fi
    status=1
  fi
done
((missing == 0)) || status=1
rm -rf "$run_dir"
exit "$status"
