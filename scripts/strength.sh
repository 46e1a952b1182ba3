#!/usr/bin/env bash
# Measures the team's strength: plays N whole games against one opponent (synch mode, one
# game at a time, niced) and reports the mean goal difference with its 95% confidence
# interval, goals, shots, possession, where the ball was (a heat map PNG per game), how often
# two of our field players stood within 2 m of each other for more than 20 cycles of open
# play, our goalie's save rate on shots on target and the lowest stamina. One CSV row per game.
#
#   scripts/strength.sh --opponent baseline|'COMMAND' [--games N] [--server PATH] [--seed N]
#                       [--bin-dir DIR] [--config FILE] [--out DIR] [--port N] [--timeout S]
#                       [--no-heatmap] [--traces]
#                       [server::NAME=VALUE ...]
#
#   --opponent  baseline: the scripted team; 'COMMAND': a team's start script, run with
#               "-h HOST -p PORT" appended; $FUZZBALL_OLCOACH_PORT holds the online coach's port,
#               e.g. 'cd /x/helios-base/src && ./start.sh -t HELIOS -P $FUZZBALL_OLCOACH_PORT'.
#   --games     games to play (default 5); --seed N: game i gets seed N+i (fuzzball-server only)
#   --server    another rcssserver-compatible binary (default: BIN/fuzzball-server)
#   --bin-dir   where our binaries are (default build/bin); the team starts with scripts/start.sh
#   --config    our team's configuration (default: config/team.yaml), as start.sh --config
#   --out       folder for game logs, the CSV (games.csv) and heat maps (default out/strength)
#   --traces    our players write their per-cycle traces into GAME_FOLDER/traces (start.sh
#               --log-dir): what each one did, cycle by cycle
#   server::... options for the server, e.g. server::half_time=20 for short test games.
# Prints a progress line with an ETA after every game and the summary at the end.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
usage() { sed -n '2,24p' "$0" | sed 's/^# \{0,1\}//'; }

opponent=baseline games=5 server_bin="" seed="" port=6000 timeout_s=1800 heatmap=1 traces=0
bin_dir="$ROOT/build/bin" out_dir="$ROOT/out/strength"
server_args=()
team_config=""
while (($#)); do
  case "$1" in
    --opponent) opponent=${2:?--opponent needs a value}; shift 2 ;;
    --games) games=${2:?--games needs a number}; shift 2 ;;
    --server) server_bin=${2:?--server needs a path}; shift 2 ;;
    --seed) seed=${2:?--seed needs a number}; shift 2 ;;
    --bin-dir) bin_dir=${2:?--bin-dir needs a folder}; shift 2 ;;
    --config) team_config=${2:?--config needs a file}; shift 2 ;;
    --out) out_dir=${2:?--out needs a folder}; shift 2 ;;
    --port) port=${2:?--port needs a number}; shift 2 ;;
    --timeout) timeout_s=${2:?--timeout needs seconds}; shift 2 ;;
    --no-heatmap) heatmap=0; shift ;;
    --traces) traces=1; shift ;;
    server::*) server_args+=("$1"); shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "strength.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ "$games" =~ ^[1-9][0-9]*$ ]] || { echo "strength.sh: --games must be >= 1" >&2; exit 2; }
bin_dir=$(cd "$bin_dir" && pwd)
if [ -n "$team_config" ]; then
  [ -f "$team_config" ] || { echo "strength.sh: config file '$team_config' not found" >&2; exit 2; }
  team_config=$(cd "$(dirname "$team_config")" && pwd)/$(basename "$team_config")
fi
default_server="$bin_dir/fuzzball-server"
[ -n "$server_bin" ] || server_bin="$default_server"
for b in "$server_bin" "$bin_dir/fuzzball-rcg-stats" "$bin_dir/fuzzball-player"; do
  [ -x "$b" ] || { echo "strength.sh: '$b' not found or not executable (build first)" >&2; exit 2; }
done
mkdir -p "$out_dir"
out_dir=$(cd "$out_dir" && pwd)
csv="$out_dir/games.csv"
echo "game,seed,log,$("$bin_dir/fuzzball-rcg-stats" --csv-header)" >"$csv"

udp_busy() { grep -qi ":$(printf '%04X' "$1") " /proc/net/udp /proc/net/udp6 2>/dev/null; }
# The first port P (P, P+1, P+2 all free) from --port upward.
while udp_busy "$port" || udp_busy $((port + 1)) || udp_busy $((port + 2)); do port=$((port + 3)); done

group_pids=()
stop_groups() {
  for pid in "${group_pids[@]}"; do kill -TERM -- "-$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  group_pids=()
}
trap 'stop_groups' EXIT
trap 'echo "strength.sh: interrupted" >&2; exit 130' INT TERM

# Plays one game into folder $1 (seed $2, may be empty); prints the game log's path.
play_game() {
  local dir=$1 game_seed=$2
  mkdir -p "$dir"
  local trace_args=()
  ((traces)) && trace_args=(--log-dir "$dir/traces")
  local args=(server::port="$port" server::coach_port=$((port + 1)) server::olcoach_port=$((port + 2))
              server::synch_mode=true server::auto_mode=true server::game_logging=true
              server::game_log_dir="$dir" server::text_logging=false "${server_args[@]}")
  [ -n "$game_seed" ] && [ "$server_bin" = "$default_server" ] && args+=(--seed "$game_seed")
  (cd "$dir" && exec setsid nice -n 10 "$server_bin" "${args[@]}" >"$dir/server.out" 2>&1) &
  local server_pid=$!
  group_pids=("$server_pid")
  for _ in $(seq 1 100); do udp_busy "$port" && break; sleep 0.05; done
  udp_busy "$port" || { cat "$dir/server.out" >&2; echo "strength.sh: no server on $port" >&2; return 1; }
  FUZZBALL_BIN_DIR="$bin_dir" setsid nice -n 10 "$ROOT/scripts/start.sh" -h 127.0.0.1 -p "$port" \
    -t Fuzzball ${team_config:+--config "$team_config"} ${trace_args[@]+"${trace_args[@]}"} \
    --goalie-ready "$dir/ours.goalie" >"$dir/fuzzball.out" 2>&1 &
  local team_pid=$!
  group_pids+=("$team_pid")
  # The first team to connect plays on the left: the opponent starts once our goalie is in
  # (at most 10 s), so that the sides do not depend on the machine's load.
  for _ in $(seq 1 200); do
    [ -s "$dir/ours.goalie" ] && break
    kill -0 "$team_pid" 2>/dev/null || break
    sleep 0.05
  done
  if [ "$opponent" = baseline ]; then
    setsid nice -n 10 "$bin_dir/fuzzball-scripted-team" -h 127.0.0.1 -p "$port" -t Baseline \
      >"$dir/opponent.out" 2>&1 &
  else
    FUZZBALL_OLCOACH_PORT=$((port + 2)) setsid nice -n 10 bash -c "$opponent -h 127.0.0.1 -p $port" \
      >"$dir/opponent.out" 2>&1 &
  fi
  group_pids+=("$!")
  local waited=0 team_left=-1
  while kill -0 "$server_pid" 2>/dev/null && ((waited < timeout_s)); do
    sleep 1; waited=$((waited + 1))
    # Our team leaves at time over. An opponent that leaves without (bye) keeps the server
    # waiting 20 silent cycles (25 s) for it, so a second later it is closed (SIGINT: it
    # writes its logs first).
    ((team_left < 0)) && ! kill -0 "$team_pid" 2>/dev/null && team_left=$waited
    if ((team_left >= 0 && waited > team_left)); then kill -INT "$server_pid" 2>/dev/null || true; fi
  done
  # A team that stopped with an error (players that could not connect) made the game void.
  local team_rc=0
  if ! kill -0 "$team_pid" 2>/dev/null; then wait "$team_pid" || team_rc=$?; fi
  stop_groups
  if ((team_rc != 0)); then
    tail -n 5 "$dir/fuzzball.out" >&2
    echo "strength.sh: our team stopped early (start.sh exit $team_rc) in $dir: the game does not count" >&2
    return 1
  fi
  ((waited < timeout_s)) || { echo "strength.sh: game in $dir timed out" >&2; return 1; }
  local rcg
  rcg=$(ls -t "$dir"/*.rcg "$dir"/*.rcg.gz 2>/dev/null | head -n 1 || true)
  [ -n "$rcg" ] || { tail -n 20 "$dir"/*.out >&2; echo "strength.sh: no game log in $dir" >&2; return 1; }
  if [[ "$rcg" == *.gz ]]; then gunzip -f "$rcg" && rcg=${rcg%.gz}; fi
  echo "$rcg"
}

start_s=$(date +%s)
for ((i = 1; i <= games; i++)); do
  game_seed=""
  [ -n "$seed" ] && game_seed=$((seed + i))
  rcg=$(play_game "$out_dir/game_$i" "$game_seed")
  if ! row=$("$bin_dir/fuzzball-rcg-stats" --csv --team Fuzzball "$rcg"); then
    tail -n 5 "$out_dir/game_$i/fuzzball.out" "$out_dir/game_$i/opponent.out" >&2
    echo "strength.sh: game $i has no usable result (did a team fail to start?)" >&2
    exit 1
  fi
  echo "$i,${game_seed:-},$rcg,$row" >>"$csv"
  if ((heatmap)); then
    "$ROOT/scripts/snapshot.sh" "$rcg" --heatmap ball --out "$out_dir/heat_ball_$i.png" >/dev/null 2>&1 ||
      echo "strength.sh: no heat map for game $i (scripts/snapshot.sh failed)" >&2
  fi
  now=$(date +%s)
  per=$(((now - start_s) / i))
  IFS=, read -r us them _ _ gf ga sf sa _ _ _ _ poss _ <<<"$row"
  printf 'game %d/%d: %s %s-%s %s  shots %s-%s  possession %.0f%%  (%ds/game, ETA %ds)\n' \
    "$i" "$games" "$us" "$gf" "$ga" "$them" "$sf" "$sa" "$(awk -v p="$poss" 'BEGIN { print p * 100 }')" \
    "$per" $((per * (games - i)))
done
python3 "$ROOT/scripts/strength_summary.py" "$csv"
echo "CSV: $csv"
