#!/usr/bin/env bash
# Training matches for the learned decision (issue 5; thesis 4.2): R runs of G games of the
# learned Fuzzball team against an opponent, the players' vectors kept between the games of
# a run (and merged with weighted strategy sharing with --wss on), reset between runs.
#
#   scripts/train.sh --runs R --games G --opponent baseline|self|'COMMAND'
#                    [--algorithm q|phc|wolf|pdwolf] [--wss on|off] [--server PATH]
#                    [--out DIR] [--seed N] [--port N] [--kickoff-wait S] [--timeout S]
#                    [server::NAME=VALUE ...]
#
#   --opponent  baseline: Fuzzball with the if-else baseline decision (the thesis's "Dummy
#               team"); self: Fuzzball with a frozen copy of the learners' current vectors;
#               'COMMAND': any team's start script, run with "-h HOST -p PORT" appended.
#   --server    an rcssserver-compatible binary (default build/bin/fuzzball-server, synch mode).
#   --out DIR   (default out/train) gets vectors/ (the players' current vector files),
#               decisions.csv, games.csv, reward.png, goal_diff.png and games/ (logs).
#   --seed N    seed of game g of run r is N + 1000 r + g (fuzzball-server only).
#   server::NAME=VALUE go to the server, e.g. server::half_time=60 for short games. Games
#               have no extra time and no penalty shoot-out (server::nr_extra_halfs=0,
#               server::penalty_shoot_outs=false) unless given here.
# Exit status 0 when all games were played, 77 when whole games cannot run on this server
# yet (no kick-off within --kickoff-wait seconds, or the game never ends), 1 on errors.
# FUZZBALL_BIN_DIR overrides the binaries' folder (then nothing is built).
set -uo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

usage() { sed -n '2,23p' "$0" | sed 's/^# \{0,1\}//'; }

runs=1 games=1 opponent=baseline algorithm=phc wss=off server_bin="" out="$ROOT/out/train"
seed=1 port=6000 kickoff_wait=30 timeout_s=3600
server_args=()
while (($#)); do
  case "$1" in
    --runs) runs=${2:?--runs needs a number}; shift 2 ;;
    --games) games=${2:?--games needs a number}; shift 2 ;;
    --opponent) opponent=${2:?--opponent needs a value}; shift 2 ;;
    --algorithm) algorithm=${2:?--algorithm needs a name}; shift 2 ;;
    --wss) wss=${2:?--wss needs on or off}; shift 2 ;;
    --server) server_bin=${2:?--server needs a path}; shift 2 ;;
    --out) out=${2:?--out needs a folder}; shift 2 ;;
    --seed) seed=${2:?--seed needs a number}; shift 2 ;;
    --port) port=${2:?--port needs a number}; shift 2 ;;
    --kickoff-wait) kickoff_wait=${2:?--kickoff-wait needs seconds}; shift 2 ;;
    --timeout) timeout_s=${2:?--timeout needs seconds}; shift 2 ;;
    server::*|player::*) server_args+=("$1"); shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "train.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
for v in runs games seed port kickoff_wait timeout_s; do
  [[ "${!v}" =~ ^[0-9]+$ ]] || { echo "train.sh: --${v//_/-} must be a number" >&2; exit 2; }
done
((runs >= 1 && games >= 1)) || { echo "train.sh: --runs and --games must be at least 1" >&2; exit 2; }
case "$algorithm" in q|phc|wolf|pdwolf) ;; *) echo "train.sh: --algorithm must be q, phc, wolf or pdwolf" >&2; exit 2 ;; esac
case "$wss" in on|off) ;; *) echo "train.sh: --wss must be on or off" >&2; exit 2 ;; esac

if [ -n "${FUZZBALL_BIN_DIR:-}" ]; then BIN=$FUZZBALL_BIN_DIR; else "$ROOT/scripts/setup.sh" || exit 1; BIN="$ROOT/build/bin"; fi
BIN=$(cd "$BIN" && pwd)
export FUZZBALL_BIN_DIR=$BIN
own_server=0
[ -n "$server_bin" ] || { server_bin="$BIN/fuzzball-server"; own_server=1; }
for b in "$server_bin" "$BIN/fuzzball-player" "$BIN/fuzzball-goalie" "$BIN/fuzzball-wss"; do
  [ -x "$b" ] || { echo "train.sh: '$b' not found or not executable" >&2; exit 1; }
done

mkdir -p "$out" && out=$(cd "$out" && pwd)
mkdir -p "$out/config" "$out/vectors" "$out/games"
# Configurations for this training: ours (learned, with the chosen algorithm) and the baseline's.
sed -e 's/^decision: .*/decision: learned/' -e "s|^formation: .*|formation: $ROOT/config/formation.yaml|" \
  "$ROOT/config/team.yaml" >"$out/config/team.yaml"
sed -e 's/^decision: .*/decision: baseline/' -e "s|^formation: .*|formation: $ROOT/config/formation.yaml|" \
  "$ROOT/config/team.yaml" >"$out/config/baseline.yaml"
sed -e "s/^algorithm: .*/algorithm: $algorithm/" "$ROOT/config/learning.yaml" >"$out/config/learning.yaml"
echo "run,game,cycle,unum,activity,candidate,value,outcome,reward" >"$out/decisions.csv"
echo "run,game,our_score,their_score,goal_diff,shots,goals,passes_completed,passes_intercepted,dribbles,possession_share,decisions,mean_reward" >"$out/games.csv"

pids=()
stop_all() {
  for pid in "${pids[@]}"; do kill -TERM -- "-$pid" 2>/dev/null || kill -TERM "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  pids=()
}
trap 'stop_all; echo "train.sh: interrupted" >&2; exit 130' INT TERM

port_busy() { grep -qi ":$(printf '%04X' "$1") " /proc/net/udp /proc/net/udp6 2>/dev/null; }
game_time() { # last cycle in the game log so far
  local rcg; rcg=$(ls "$1"/*.rcg 2>/dev/null | head -n 1)
  [ -n "$rcg" ] || { echo 0; return; }
  grep -a -o '^(show [0-9]*' "$rcg" 2>/dev/null | tail -n 1 | tr -dc '0-9' || true
}

# Plays game $2 of run $1 into $3; writes "OUR THEIR" to $3/score; 77 when games cannot run.
play_game() {
  local r=$1 g=$2 dir=$3
  mkdir -p "$dir/decisions"
  for p in "$port" $((port + 1)) $((port + 2)); do
    port_busy "$p" && { echo "train.sh: UDP port $p is in use; choose --port N" >&2; return 1; }
  done
  local args=(server::port="$port" server::coach_port=$((port + 1)) server::olcoach_port=$((port + 2))
              server::synch_mode=true server::auto_mode=true server::game_logging=true
              server::game_log_dir="$dir" server::game_log_dated=false server::text_logging=false
              server::nr_extra_halfs=0 server::penalty_shoot_outs=false "${server_args[@]}")
  ((own_server)) && args+=(--seed $((seed + 1000 * r + g)))
  (cd "$dir" && exec setsid "$server_bin" "${args[@]}" >"$dir/server.out" 2>&1) &
  local server_pid=$!
  pids=("$server_pid")
  for _ in $(seq 1 100); do port_busy "$port" && break; sleep 0.05; done
  port_busy "$port" || { cat "$dir/server.out" >&2; echo "train.sh: the server did not open port $port" >&2; stop_all; return 1; }

  FUZZBALL_LEARNING=on FUZZBALL_VECTORS_DIR="$out/vectors" FUZZBALL_DECISIONS_DIR="$dir/decisions" \
    FUZZBALL_LEARNING_CONFIG="$out/config/learning.yaml" \
    setsid "$ROOT/scripts/start.sh" -h 127.0.0.1 -p "$port" -t Fuzzball --config "$out/config/team.yaml" \
    >"$dir/ours.out" 2>&1 &
  pids+=("$!")
  sleep 0.3
  case "$opponent" in
    baseline)
      setsid "$ROOT/scripts/start.sh" -h 127.0.0.1 -p "$port" -t Baseline --config "$out/config/baseline.yaml" \
        >"$dir/theirs.out" 2>&1 & ;;
    self)
      mkdir -p "$dir/opponent_vectors"
      cp "$out"/vectors/player_*.yaml "$dir/opponent_vectors/" 2>/dev/null || true
      FUZZBALL_LEARNING=off FUZZBALL_VECTORS_DIR="$dir/opponent_vectors" FUZZBALL_DECISIONS_DIR="" \
        FUZZBALL_LEARNING_CONFIG="$out/config/learning.yaml" \
        setsid "$ROOT/scripts/start.sh" -h 127.0.0.1 -p "$port" -t Self --config "$out/config/team.yaml" \
        >"$dir/theirs.out" 2>&1 & ;;
    *) setsid bash -c "$opponent -h 127.0.0.1 -p $port" >"$dir/theirs.out" 2>&1 & ;;
  esac
  pids+=("$!")

  local elapsed=0 t=0
  while kill -0 "$server_pid" 2>/dev/null; do
    sleep 1
    elapsed=$((elapsed + 1))
    t=$(game_time "$dir"); t=${t:-0}
    if ((t == 0 && elapsed >= kickoff_wait)); then
      echo "train.sh: no kick-off within $kickoff_wait s (game time still 0): whole games cannot run on $server_bin yet" >&2
      stop_all; return 77
    fi
    if ((elapsed >= timeout_s)); then
      echo "train.sh: the game did not end within $timeout_s s (game time $t): whole games cannot run on $server_bin yet" >&2
      stop_all; return 77
    fi
  done
  # The players leave at time over and save their vectors; give them a moment.
  for pid in "${pids[@]:1}"; do
    for _ in $(seq 1 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  done
  stop_all
  local rcg final
  rcg=$(ls "$dir"/*.rcg 2>/dev/null | head -n 1)
  [ -n "$rcg" ] || { echo "train.sh: no game log in $dir" >&2; return 1; }
  final=$(grep -a '^(team ' "$rcg" | tail -n 1)
  read -r _ _ lname _ lscore rscore _ <<<"${final//[()]/ }"
  if [ "$lname" = Fuzzball ]; then echo "${lscore:-0} ${rscore:-0}" >"$dir/score"
  else echo "${rscore:-0} ${lscore:-0}" >"$dir/score"; fi
}

summarise_game() { # run game dir our their -> appends decisions.csv / games.csv, prints the summary
  local r=$1 g=$2 dir=$3 ours=$4 theirs=$5
  for f in "$dir"/decisions/player_*.csv; do
    [ -f "$f" ] && tail -n +2 "$f" | sed "s/^/$r,$g,/" >>"$out/decisions.csv"
  done
  local share
  share=$(cat "$dir"/decisions/player_*.possession 2>/dev/null |
          awk '{ if ($1 + $2 > 0) { s += $1 / ($1 + $2); n++ } } END { if (n) printf "%.4f", s / n; else printf "" }')
  awk -F, -v r="$r" -v g="$g" -v ours="$ours" -v theirs="$theirs" -v share="$share" '
    $1 == r && $2 == g {
      n++
      if ($5 == "shoot") { shots++; if ($8 == "goal_for") goals++ }
      if ($5 == "pass") {
        if ($8 == "teammate" || $8 == "goal_for") done_++
        if ($8 == "opponent" || $8 == "setplay_theirs" || $8 == "goal_against") lost++
      }
      if ($5 == "dribble") dribbles++
      if ($9 != "") { sum += $9; rewarded++ }
    }
    END {
      mean = rewarded ? sprintf("%.4f", sum / rewarded) : ""
      printf "%d,%d,%d,%d,%d,%d,%d,%d,%d,%d,%s,%d,%s\n", r, g, ours, theirs, ours - theirs,
             shots, goals, done_, lost, dribbles, share, n, mean
    }' "$out/decisions.csv" >>"$out/games.csv"
}

echo "train.sh: $runs run(s) x $games game(s), $algorithm, WSS $wss, opponent $opponent -> $out"
for r in $(seq 1 "$runs"); do
  rm -f "$out"/vectors/player_*.yaml "$out"/vectors/*.bak "$out"/vectors/*.tmp.*  # back to the initial values
  for g in $(seq 1 "$games"); do
    dir="$out/games/r${r}_g${g}"
    rm -rf "$dir"
    play_game "$r" "$g" "$dir"; status=$?
    ((status == 0)) || exit "$status"
    read -r ours theirs <"$dir/score"
    summarise_game "$r" "$g" "$dir" "$ours" "$theirs"
    line=$(tail -n 1 "$out/games.csv")
    IFS=, read -r _ _ _ _ _ shots goals pc pi dr share n mean <<<"$line"
    echo "run $r/$runs game $g/$games: Fuzzball $ours - $theirs $opponent | $n decisions, mean reward ${mean:-n/a}, shots $shots, passes $pc/$((pc + pi)) completed, dribbles $dr, possession ${share:-n/a}"
    if [ "$wss" = on ] && ((g < games)); then
      "$BIN/fuzzball-wss" merge --in "$out/vectors" --out "$out/vectors" >"$dir/wss.out" 2>&1 ||
        { cat "$dir/wss.out" >&2; echo "train.sh: fuzzball-wss failed" >&2; exit 1; }
    fi
  done
done
"$ROOT/scripts/plot_training.sh" "$out" || echo "train.sh: plots failed (CSVs are complete)" >&2
echo "train.sh: wrote $out/decisions.csv, $out/games.csv, $out/reward.png, $out/goal_diff.png"
