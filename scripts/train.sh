#!/usr/bin/env bash
# Training matches for the learned decision (thesis 4.2): one series of R runs of G games of
# the learned Fuzzball team, the players' vectors kept between the games of a run (merged
# with weighted strategy sharing with --wss on), reset between runs. Runs are independent
# and can play at once (--jobs N, or one Slurm array task each with --engine slurm); the
# games of a run are played in order. Re-running the same command continues every run
# after its last finished game (docs/training.md: layout, resume, figures).
#
#   scripts/train.sh --runs R --games G [--opponent O | --opponents O1,O2,...]
#                    [--algorithm q|phc|wolf|pdwolf] [--wss on|off] [--server PATH]
#                    [--out DIR] [--seed N] [--port N] [--kickoff-wait S] [--timeout S]
#                    [--retries N] [--jobs N] [--engine local|slurm] [--partition P] [--time T]
#                    [--sbatch OPTION]... [--wait] [--name NAME] [--collect]
#                    [server::NAME=VALUE ...] [learning::KEY=VALUE ...]
#
#   --opponent  baseline (default): Fuzzball with the if-else baseline decision (the
#               thesis's "Dummy team"); self: Fuzzball with a frozen copy of the learners'
#               current vectors; 'COMMAND': any team's start script, run with
#               "-h HOST -p PORT" appended ($FUZZBALL_OLCOACH_PORT: the online coach's
#               port of that game, helios-base's -P).
#   --opponents one opponent per game, comma-separated, the last repeats; an item in single
#               quotes may hold commas: baseline,baseline,'../helios/start.sh -t H'
#   --server    an rcssserver-compatible binary (default FUZZBALL_BIN_DIR/fuzzball-server).
#   --out DIR   (default out/train): runs/rR/ (each run's games, results, vectors),
#               decisions.csv, games.csv, curve.csv, reward.png, goal_diff.png.
#   --seed N    seed of game g of run r is N + 1000 r + g (fuzzball-server only).
#   --port N    first UDP port block tried (3 ports); by default a free block is found at
#               run time (locks in FUZZBALL_PORT_LOCK_DIR, default /tmp/fuzzball-ports).
#   --jobs N    runs played at once on this machine (GNU parallel); default cores /
#               FUZZBALL_CORES_PER_GAME (default 1, measured in docs/training.md).
#   --engine slurm  one `sbatch --array` job, one task per unfinished run; --partition,
#               --time and every --sbatch OPTION go to sbatch; --wait waits for the tasks
#               and then collects. OUT must be on a filesystem the nodes share.
#   --collect   (re)builds the CSVs and plots from the finished games and says which runs
#               are incomplete (and, for Slurm, which tasks still run).
#   server::NAME=VALUE go to the server, e.g. server::half_time=60 for short games. Games
#               have no extra time and no penalty shoot-out unless given here, and kick off
#               20 cycles after all 22 players are connected (server::kick_off_wait=20).
#   learning::KEY=VALUE change a value of the learned team's config/learning.yaml for this
#               series, e.g. learning::learner.gamma=0.5 learning::shoot.max_distance_m=22
#               (ablations; the key must exist, the value be of its kind). Not algorithm,
#               learning, seed or the folders: train.sh sets those.
#   --retries N a game that fails is played again from its start up to N times (default 1)
#               before the run stops; not when a team refused its config or vectors.
# Exits 0 when every game was played (or submitted), 1 on errors (a game that does not kick
# off within --kickoff-wait or end within --timeout, a team that fails, each --retries
# times more), 2 on bad arguments.
# FUZZBALL_BIN_DIR overrides the binaries' folder (then nothing is built).
set -uo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
SELF="$ROOT/scripts/train.sh"
usage() { awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "$0"; }
die() { echo "train.sh: $*" >&2; exit 1; }
bad() { echo "train.sh: $*" >&2; exit 2; }

runs=1 games=1 opponent_list=baseline algorithm=phc wss=off server_bin="" out="$ROOT/out/train"
seed=1 port="" kickoff_wait=120 timeout_s=3600 retries=1 jobs="" engine=local partition="" time_limit=""
mode=all only_run="" wait_slurm=0 name=""
server_args=() learning_args=() sbatch_args=()
cores_per_game=${FUZZBALL_CORES_PER_GAME:-1}
while (($#)); do
  case "$1" in
    --runs) runs=${2:?--runs needs a number}; shift 2 ;;
    --games) games=${2:?--games needs a number}; shift 2 ;;
    --opponent|--opponents) opponent_list=${2:?$1 needs a value}; shift 2 ;;
    --algorithm) algorithm=${2:?--algorithm needs a name}; shift 2 ;;
    --wss) wss=${2:?--wss needs on or off}; shift 2 ;;
    --server) server_bin=${2:?--server needs a path}; shift 2 ;;
    --out) out=${2:?--out needs a folder}; shift 2 ;;
    --seed) seed=${2:?--seed needs a number}; shift 2 ;;
    --port) port=${2:?--port needs a number}; shift 2 ;;
    --kickoff-wait) kickoff_wait=${2:?--kickoff-wait needs seconds}; shift 2 ;;
    --timeout) timeout_s=${2:?--timeout needs seconds}; shift 2 ;;
    --jobs) jobs=${2:?--jobs needs a number}; shift 2 ;;
    --retries) retries=${2:?--retries needs a number}; shift 2 ;;
    --engine) engine=${2:?--engine needs local or slurm}; shift 2 ;;
    --partition) partition=${2:?--partition needs a name}; shift 2 ;;
    --time) time_limit=${2:?--time needs a Slurm time limit}; shift 2 ;;
    --sbatch) sbatch_args+=("${2:?--sbatch needs an option}"); shift 2 ;;
    --wait) wait_slurm=1; shift ;;
    --name) name=${2:?--name needs a name}; shift 2 ;;
    --collect) mode=collect; shift ;;
    --prepare) mode=prepare; shift ;;          # experiment.sh: set up OUT only
    --print-jobs) mode=print-jobs; shift ;;    # experiment.sh: one command line per unfinished run
    --run) mode=run; only_run=${2:?--run needs a run number}; shift 2 ;;  # play one run
    server::*|player::*) server_args+=("$1"); shift ;;
    learning::*) learning_args+=("${1#learning::}"); shift ;;
    -h|--help) usage; exit 0 ;;
    *) bad "unknown argument '$1' (see --help)" ;;
  esac
done
for v in runs games seed kickoff_wait timeout_s retries cores_per_game; do
  [[ "${!v}" =~ ^[0-9]+$ ]] || bad "--${v//_/-} must be a number, not '${!v}'"
done
for v in port jobs only_run; do
  [ -z "${!v}" ] || [[ "${!v}" =~ ^[0-9]+$ ]] || bad "--${v//_/-} must be a number, not '${!v}'"
done
((runs >= 1 && games >= 1)) || bad "--runs and --games must be at least 1"
case "$algorithm" in q|phc|wolf|pdwolf) ;; *) bad "--algorithm must be q, phc, wolf or pdwolf" ;; esac
case "$wss" in on|off) ;; *) bad "--wss must be on or off" ;; esac
case "$engine" in local|slurm) ;; *) bad "--engine must be local or slurm" ;; esac
[ -z "$only_run" ] || ((only_run >= 1 && only_run <= runs)) || bad "--run must be 1..$runs"
((cores_per_game >= 1)) || bad "FUZZBALL_CORES_PER_GAME must be at least 1"
for a in "${learning_args[@]}"; do
  case "${a%%=*}" in
    algorithm) bad "learning::algorithm: use --algorithm" ;;
    learning|seed|vectors_dir|decisions_dir) bad "learning::${a%%=*}: set by train.sh itself" ;;
  esac
done
[ -n "$jobs" ] || jobs=$(( $(nproc) / cores_per_game ))
((jobs >= 1)) || jobs=1

# --opponents: split at commas outside single quotes; game g plays opponents[min(g, n) - 1].
opponents=() item="" quoted=0
for ((i = 0; i < ${#opponent_list}; i++)); do
  c=${opponent_list:i:1}
  if [ "$c" = "'" ]; then quoted=$((1 - quoted))
  elif [ "$c" = , ] && ((!quoted)); then opponents+=("$item"); item=""
  else item+=$c; fi
done
opponents+=("$item")
((!quoted)) || bad "--opponents: unbalanced single quote in '$opponent_list'"
for o in "${opponents[@]}"; do [ -n "${o// }" ] || bad "--opponents: empty item in '$opponent_list'"; done
# Game $1's opponent into opp (no subshell: between games every fork counts).
set_opponent() { local n=${#opponents[@]}; opp=${opponents[$(( $1 < n ? $1 - 1 : n - 1 ))]}; }

if [ -n "${FUZZBALL_BIN_DIR:-}" ]; then BIN=$FUZZBALL_BIN_DIR
elif [ "$mode" = collect ]; then BIN="$ROOT/build/bin"
else "$ROOT/scripts/setup.sh" || exit 1; BIN="$ROOT/build/bin"; fi
if [ "$mode" != collect ]; then
  BIN=$(cd "$BIN" 2>/dev/null && pwd) || die "binaries folder '$BIN' not found"
  export FUZZBALL_BIN_DIR=$BIN
  own_server=0
  [ -n "$server_bin" ] || { server_bin="$BIN/fuzzball-server"; own_server=1; }
  for b in "$server_bin" "$BIN/fuzzball-player" "$BIN/fuzzball-goalie" "$BIN/fuzzball-wss"; do
    [ -x "$b" ] || die "'$b' not found or not executable"
  done
  for t in setsid setpriv flock; do
    command -v "$t" >/dev/null || die "$t not found (Debian util-linux)"
  done
fi

mkdir -p "$out" 2>/dev/null || die "cannot create the output folder '$out'"
out=$(cd "$out" && pwd)
[ -n "$name" ] || name=$(basename "$out")

# What the results depend on; a folder started with other settings is not continued.
settings() {
  printf 'games=%s\nalgorithm=%s\nwss=%s\nseed=%s\nserver=%s\n' "$games" "$algorithm" "$wss" "$seed" \
    "${server_bin:-fuzzball-server}"
  local i=0 o; for o in "${opponents[@]}"; do i=$((i + 1)); printf 'opponent.%d=%s\n' "$i" "$o"; done
  local a; for a in "${server_args[@]}"; do printf 'option=%s\n' "$a"; done
  for a in "${learning_args[@]}"; do printf 'learning=%s\n' "$a"; done
}
atomic_write() { # FILE < content
  local tmp; tmp=$(mktemp "$1.tmp.XXXXXX") || return 1
  cat >"$tmp" && mv -f "$tmp" "$1"
}
check_settings() {
  local want; want=$(settings)
  if [ ! -f "$out/settings" ]; then
    [ "$mode" = run ] && die "$out/settings not found on $(hostname): the output folder must be set up by train.sh (and, under Slurm, be on a filesystem the nodes share)"
    return 0
  fi
  [ "$want" = "$(cat "$out/settings")" ] && return 0
  local diffline key
  diffline=$(diff <(cat "$out/settings") <(echo "$want") | grep -m 1 '^[<>]' || true)
  key=${diffline:2}; key=${key%%=*}
  die "$out/settings: this folder was started with other settings ($key: was '$(grep -m 1 "^$key=" "$out/settings" | cut -d= -f2-)', now '$(echo "$want" | grep -m 1 "^$key=" | cut -d= -f2-)'); use the same settings to continue it, or another --out"
}

prepare() {
  check_settings
  mkdir -p "$out/config" "$out/runs" || die "cannot write in $out"
  # Configurations for this training: ours (learned, with the chosen algorithm) and the baseline's.
  sed -e 's/^decision: .*/decision: learned/' -e "s|^formation: .*|formation: $ROOT/config/formation.yaml|" \
    "$ROOT/config/team.yaml" | atomic_write "$out/config/team.yaml"
  sed -e 's/^decision: .*/decision: baseline/' -e "s|^formation: .*|formation: $ROOT/config/formation.yaml|" \
    "$ROOT/config/team.yaml" | atomic_write "$out/config/baseline.yaml"
  sed -e "s/^algorithm: .*/algorithm: $algorithm/" "$ROOT/config/learning.yaml" | atomic_write "$out/config/learning.yaml"
  if ((${#learning_args[@]})); then
    python3 "$ROOT/scripts/learning_options.py" "$out/config/learning.yaml" "$out/config/learning.yaml" \
      "${learning_args[@]}" || bad "learning:: options refused (above)"
  fi
  [ -f "$out/settings" ] || settings | atomic_write "$out/settings"
}

done_games() { # RUN -> number of finished games (the done/gG folders are committed in order)
  local g=0
  while ((g < games)) && [ -f "$out/runs/r$1/done/g$((g + 1))/games.csv" ]; do g=$((g + 1)); done
  echo "$g"
}
unfinished_runs() { local r; for r in $(seq 1 "$runs"); do (($(done_games "$r") < games)) && echo "$r"; done; }

# ---- progress: per game one line; ETA over the whole campaign (FUZZBALL_CAMPAIGN_*) ----
count_campaign_done() { # -> campaign_done: the finished games, DIR[/SERIES[/SUB]]/runs/rR/done/gG
  local d=${FUZZBALL_CAMPAIGN_DIR:-$out} f=()
  shopt -s nullglob
  f=("$d"/runs/r*/done/g*/games.csv "$d"/*/runs/r*/done/g*/games.csv "$d"/*/*/runs/r*/done/g*/games.csv)
  shopt -u nullglob
  campaign_done=${#f[@]}
}
init_campaign() { # what is not set yet; exported so that every worker counts the same campaign
  export FUZZBALL_CAMPAIGN_DIR=${FUZZBALL_CAMPAIGN_DIR:-$out}
  export FUZZBALL_CAMPAIGN_TOTAL=${FUZZBALL_CAMPAIGN_TOTAL:-$((runs * games))}
  export FUZZBALL_CAMPAIGN_START=${FUZZBALL_CAMPAIGN_START:-$EPOCHSECONDS}
  count_campaign_done
  export FUZZBALL_CAMPAIGN_DONE0=${FUZZBALL_CAMPAIGN_DONE0:-$campaign_done}
  [ -n "${FUZZBALL_PROGRESS_TTY:-}" ] || { FUZZBALL_PROGRESS_TTY=0; [ -t 2 ] && FUZZBALL_PROGRESS_TTY=1; }
  export FUZZBALL_PROGRESS_TTY
}
hms() { # SECONDS -> hms_text, e.g. 1h05m, 3m20s, 42s
  local s=$1
  if ((s >= 3600)); then printf -v hms_text '%dh%02dm' $((s / 3600)) $((s % 3600 / 60))
  elif ((s >= 60)); then printf -v hms_text '%dm%02ds' $((s / 60)) $((s % 60))
  else printf -v hms_text '%ds' "$s"; fi
}
progress() { # -> progress_line "campaign D/T games, ETA ..." (+ a bar line on a terminal)
  local d t d0 el eta="" bar rest
  count_campaign_done
  d=$campaign_done t=${FUZZBALL_CAMPAIGN_TOTAL:-0} d0=${FUZZBALL_CAMPAIGN_DONE0:-0}
  el=$(( EPOCHSECONDS - ${FUZZBALL_CAMPAIGN_START:-$EPOCHSECONDS} ))
  if ((d > d0 && t > d)); then hms $(( el * (t - d) / (d - d0) )); eta=", ETA $hms_text"
  elif ((t <= d)); then eta=", done"; fi
  progress_line="campaign $d/$t games$eta"
  if [ "${FUZZBALL_PROGRESS_TTY:-0}" = 1 ] && ((t > 0)); then
    printf -v bar '%*s' $((40 * d / t)) ''; printf -v rest '%*s' $((40 - 40 * d / t)) ''
    echo "[${bar// /#}${rest// /.}] $((100 * d / t))% $d/$t games${eta#,}" >&2
  fi
}

# ---- one game ----
# Between two games and while the players connect, forks are the cost (10-40 ms each on a
# loaded machine, and they compete with the 22 starting players for the CPU): the polling
# below uses builtins only. nap: a sleep without a process (a read that times out on a
# pipe nobody writes to).
exec {nap_fd}<> <(:)
nap() { read -r -t "$1" -u "$nap_fd" _ || true; }
# Exits are polled with kill -0, not waited for with `wait -n`: bash moves a child that ended
# during another wait out of its job table, and `wait -n PID` then no longer sees it ("no
# such job") while a plain `wait PID` still returns its status.
wait_exit() { # PID SECONDS -> PID's exit status once it ends, 124 if it still runs after SECONDS
  local k code=0
  for ((k = 0; k < $2 * 100; k++)); do kill -0 "$1" 2>/dev/null || break; nap 0.01; done
  kill -0 "$1" 2>/dev/null && return 124
  wait "$1" || code=$?
  return "$code"
}
pids=() port_fd=""
stop_all() {
  local pid
  for pid in "${pids[@]}"; do kill -TERM -- "-$pid" 2>/dev/null || kill -TERM "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  pids=()
}
release_ports() { [ -z "$port_fd" ] || { eval "exec $port_fd>&-"; port_fd=""; }; }
port_busy() { # UDP port $1 bound on this machine? (polled: builtins only)
  local hex lines=()
  printf -v hex ':%04X ' "$1"
  mapfile -t lines </proc/net/udp
  [ -r /proc/net/udp6 ] && mapfile -t -O "${#lines[@]}" lines </proc/net/udp6
  [[ "${lines[*]}" == *"$hex"* ]]
}
# A free block of 3 UDP ports, held (flock) until release_ports so that no other training on
# this machine takes it; a port bound by anything else is skipped.
claim_ports() {
  local lockdir=${FUZZBALL_PORT_LOCK_DIR:-/tmp/fuzzball-ports} first p i fd
  [ -d "$lockdir" ] || { mkdir -p "$lockdir" 2>/dev/null && chmod 1777 "$lockdir" 2>/dev/null; }
  first=${port:-$((20000 + 3 * ((RANDOM * 32768 + RANDOM + $$) % 13000)))}
  for ((i = 0; i < 500; i++)); do
    p=$((first + 3 * i)); ((p + 2 <= 65535)) || p=$((20000 + (p - 20000) % 39000))
    exec {fd}>"$lockdir/$p.lock" || continue
    if flock -n "$fd"; then
      if ! port_busy "$p" && ! port_busy $((p + 1)) && ! port_busy $((p + 2)); then
        port_fd=$fd game_port=$p; return 0
      fi
    fi
    eval "exec $fd>&-"
  done
  die "no free block of 3 UDP ports found from $first on (locks in $lockdir)"
}
game_time() { # last cycle in the game log so far
  local rcg=()
  shopt -s nullglob; rcg=("$1"/*.rcg); shopt -u nullglob
  ((${#rcg[@]})) || { echo 0; return; }
  grep -a -o '^(show [0-9]*' "${rcg[0]}" 2>/dev/null | tail -n 1 | tr -dc '0-9' || true
}
# Started processes die with this script, even on kill -9 (parent-death signal), so that a
# cut-off game never goes on writing beside its replay.
spawn() { setsid setpriv --pdeathsig TERM "$@"; }

team_failed() { # WHO LOG STATUS VECTORS_SOURCE
  echo "--- $2 (last lines)" >&2
  tail -n 15 "$2" >&2
  local files f
  files=$(grep -o 'player_[0-9]*\.yaml' "$2" | sort -u)
  for f in $files; do
    echo "train.sh: vector file $f: refused by the player; the copy it was given came from ${4:-the initial values}/$f, which is left as it was" >&2
  done
  echo "train.sh: run $r game $g: $1 exited with status $3 before the game ended" >&2
  # A refused vector file or configuration: playing the game again cannot help.
  { [ -n "$files" ] || grep -q 'could not be set up' "$2"; } && setup_failed=1
  return 0
}

# Plays game $g of run $r in $gdir (made empty, with decisions/, by the caller) with the
# vectors in $vec; sets game_rcg to its game log.
play_game() {
  local opp=$1 src=$2 attempt status=1
  setup_failed=0
  for attempt in 1 2 3; do
    ((attempt == 1)) || { rm -rf "$gdir"; mkdir -p "$gdir/decisions"; }
    claim_ports
    play_on_port "$opp" "$src"; status=$?
    release_ports
    ((status == 3)) || { ((setup_failed)) && return 4; return "$status"; }  # 3: port taken: try another
  done
  return 1
}
play_on_port() {
  local opp=$1 src=$2 p=$game_port i
  local args=(server::port="$p" server::coach_port=$((p + 1)) server::olcoach_port=$((p + 2))
              server::synch_mode=true server::auto_mode=true server::game_logging=true
              server::game_log_dir="$gdir" server::game_log_dated=false server::text_logging=false
              server::nr_extra_halfs=0 server::penalty_shoot_outs=false server::kick_off_wait=20
              "${server_args[@]}")
  local game_seed=$((seed + 1000 * r + g))
  echo "$game_seed" >"$gdir/seed"
  # fuzzball-server: the game's seed, and nothing sent before all 22 players are connected
  # (what a player is told before kick-off must not depend on when it connected).
  ((own_server)) && args+=(--seed "$game_seed" --wait-for-players 22)
  # The players' random draws (the learned decision's ties) come from the game's seed too.
  local line
  while IFS= read -r line || [ -n "$line" ]; do
    [[ $line == "seed: "* ]] && line="seed: $game_seed"
    printf '%s\n' "$line"
  done <"$out/config/learning.yaml" >"$gdir/learning.yaml"
  (cd "$gdir" && exec setsid setpriv --pdeathsig TERM "$server_bin" "${args[@]}" >"$gdir/server.out" 2>&1) &
  local server_pid=$!
  pids=("$server_pid")
  for ((i = 0; i < 500; i++)); do port_busy "$p" && break; kill -0 "$server_pid" 2>/dev/null || break; nap 0.01; done
  if ! port_busy "$p"; then
    stop_all
    grep -qi 'address already in use\|bind' "$gdir/server.out" && return 3
    cat "$gdir/server.out" >&2; echo "train.sh: the server did not open port $p" >&2; return 1
  fi

  FUZZBALL_LEARNING=on FUZZBALL_VECTORS_DIR="$vec" FUZZBALL_DECISIONS_DIR="$gdir/decisions" \
    FUZZBALL_LEARNING_CONFIG="$gdir/learning.yaml" \
    spawn "$ROOT/scripts/start.sh" -h 127.0.0.1 -p "$p" -t Fuzzball --config "$out/config/team.yaml" \
    --goalie-ready "$gdir/ours.goalie" >"$gdir/ours.out" 2>&1 &
  pids+=("$!")
  # The first team to connect plays on the left: the opponent connects after our goalie,
  # so that the sides do not depend on the machine's load. Our start scripts are started
  # at once and wait for it themselves (start.sh --after); another team's command is
  # started once our goalie is connected.
  local after=(--after "$gdir/ours.goalie")
  case "$opp" in
    baseline)
      spawn "$ROOT/scripts/start.sh" -h 127.0.0.1 -p "$p" -t Baseline --config "$out/config/baseline.yaml" \
        "${after[@]}" >"$gdir/theirs.out" 2>&1 & ;;
    self)
      mkdir -p "$gdir/opponent_vectors"
      cp "$vec"/player_*.yaml "$gdir/opponent_vectors/" 2>/dev/null || true
      FUZZBALL_LEARNING=off FUZZBALL_VECTORS_DIR="$gdir/opponent_vectors" FUZZBALL_DECISIONS_DIR="" \
        FUZZBALL_LEARNING_CONFIG="$gdir/learning.yaml" \
        spawn "$ROOT/scripts/start.sh" -h 127.0.0.1 -p "$p" -t Self --config "$out/config/team.yaml" \
        "${after[@]}" >"$gdir/theirs.out" 2>&1 & ;;
    *)
      for ((i = 0; i < 1000; i++)); do
        [ -s "$gdir/ours.goalie" ] && break
        kill -0 "${pids[1]}" 2>/dev/null || break
        nap 0.01
      done
      FUZZBALL_OLCOACH_PORT=$((p + 2)) spawn bash -c "$opp -h 127.0.0.1 -p $p" >"$gdir/theirs.out" 2>&1 & ;;
  esac
  pids+=("$!")
  local -A exited=()
  local start=$SECONDS t=0 pid code polls=0 server_code=0 ours_left=-1
  local who=("" "the Fuzzball team" "the opponent ($opp)") logs=("" "$gdir/ours.out" "$gdir/theirs.out")
  while kill -0 "$server_pid" 2>/dev/null; do
    # Polled every 20 ms with builtins, so that the next game starts soon after this one
    # ends; the game log is read every 0.5 s until the kick-off, then every 2 s.
    nap 0.02; polls=$((polls + 1))
    # A team that fails (a refused vector file, no connection, a crash) stops the training.
    for i in 1 2; do
      pid=${pids[$i]}
      [ -z "${exited[$i]:-}" ] && ! kill -0 "$pid" 2>/dev/null || continue
      code=0; wait "$pid" || code=$?
      exited[$i]=$code
      if ((code != 0)) && kill -0 "$server_pid" 2>/dev/null; then
        team_failed "${who[$i]}" "${logs[$i]}" "$code" "$src"; stop_all; return 1
      fi
    done
    # Our players leave at time over, their vectors saved. An opponent that leaves without
    # (bye) keeps the server waiting 20 silent cycles (25 s) for it: close it a second later
    # (SIGINT: it writes its logs first).
    [ "${exited[1]:-}" = 0 ] && ((ours_left < 0)) && ours_left=$polls
    if ((ours_left >= 0 && polls - ours_left == 50)); then kill -INT "$server_pid" 2>/dev/null || true; fi
    if ((t == 0 && polls % 25 == 0)) || ((polls % 100 == 0)); then t=$(game_time "$gdir"); t=${t:-0}; fi
    if ((t == 0 && SECONDS - start >= kickoff_wait)); then
      echo "train.sh: run $r game $g: no kick-off within $kickoff_wait s (game time still 0) on $server_bin; logs in $gdir" >&2
      stop_all; return 1
    fi
    if ((SECONDS - start >= timeout_s)); then
      echo "train.sh: run $r game $g: the game did not end within $timeout_s s (game time $t); logs in $gdir" >&2
      stop_all; return 1
    fi
  done
  wait "$server_pid" || server_code=$?
  ((server_code == 0)) || { tail -n 15 "$gdir/server.out" >&2; echo "train.sh: run $r game $g: the server exited with status $server_code" >&2; stop_all; return 1; }
  # The players leave at time over and save their vectors: wait for their exit (10 s at most).
  for i in 1 2; do
    [ -n "${exited[$i]:-}" ] && continue
    code=0; wait_exit "${pids[$i]}" 10 || code=$?
    ((code == 124)) && continue
    ((code == 0 || i == 2)) || { team_failed "${who[$i]}" "${logs[$i]}" "$code" "$src"; stop_all; return 1; }
  done
  stop_all
  local rcg=()
  shopt -s nullglob; rcg=("$gdir"/*.rcg); shopt -u nullglob
  ((${#rcg[@]})) || { echo "train.sh: no game log in $gdir" >&2; return 1; }
  game_rcg=${rcg[0]}
}

# Game $g's results into $1 (a folder): decisions.csv (rows "run,game,..."), games.csv (one row).
summarise_game() {
  local dest=$1 wall=$2 files=()
  # One awk for everything (forks are slow on a loaded machine, and this is between games):
  # the score (the game log's last "(team" line), the players' decision rows, prefixed
  # "run,game,", and the possession shares.
  shopt -s nullglob
  files=("$gdir"/decisions/player_*.csv "$gdir"/decisions/player_*.possession)
  shopt -u nullglob
  : >"$dest/decisions.csv"
  awk -F, -v r="$r" -v g="$g" -v wall="$wall" -v rcg="$game_rcg" -v rows="$dest/decisions.csv" '
    FILENAME == rcg { if (/^\(team /) team = $0; next }
    FILENAME ~ /[.]possession$/ {
      split($0, a, " ")
      if (a[1] + a[2] > 0) { ps += a[1] / (a[1] + a[2]); pn++ }
      next
    }
    FNR > 1 {
      print r "," g "," $0 > rows
      n++
      if ($3 == "shoot") { shots++; if ($6 == "goal_for") goals++ }
      if ($3 == "pass") {
        if ($6 == "teammate" || $6 == "goal_for") done_++
        if ($6 == "opponent" || $6 == "setplay_theirs" || $6 == "goal_against") lost++
      }
      if ($3 == "dribble") dribbles++
      if ($7 != "") { sum += $7; rewarded++ }
    }
    END {
      gsub(/[()]/, " ", team); split(team, f, " ")   # team TIME LEFT RIGHT LSCORE RSCORE
      if (f[3] == "Fuzzball") { ours = f[5] + 0; theirs = f[6] + 0 } else { ours = f[6] + 0; theirs = f[5] + 0 }
      mean = rewarded ? sprintf("%.4f", sum / rewarded) : ""
      share = pn ? sprintf("%.4f", ps / pn) : ""
      printf "%d,%d,%d,%d,%d,%d,%d,%d,%d,%d,%s,%d,%s,%s\n", r, g, ours, theirs, ours - theirs,
             shots, goals, done_, lost, dribbles, share, n, mean, wall
    }' "$game_rcg" "${files[@]}" >"$dest/games.csv"
}

# Plays the unfinished games of run $1. Each finished game is committed as runs/rR/done/gG/
# (games.csv row, decisions.csv rows, the vectors after the game and the WSS merge) by one
# rename, so that a run cut off anywhere resumes after its last committed game.
play_run() {
  r=$1
  local rdir="$out/runs/r$r" lock last src opp ours theirs t0 wall mean n
  mkdir -p "$rdir/done" "$rdir/games" || die "cannot write in $rdir"
  exec {lock}>"$rdir/lock"
  flock -n "$lock" || die "run $r of $out is being played by another process (lock $rdir/lock)"
  rm -rf "$rdir"/done/*.tmp "$rdir"/work.*
  last=$(done_games "$r")
  ((last == 0)) || echo "train.sh: [$name] run $r/$runs: continuing after game $last/$games"
  for ((g = last + 1; g <= games; g++)); do
    src=""; ((g > 1)) && src="$rdir/done/g$((g - 1))/vectors"
    # The game is played in work/ (its vectors) and games/gG/ (logs); committing it is one
    # rename of work/ to done/gG/, so that a run cut off anywhere resumes after its last
    # committed game.
    local work="$rdir/work.$$.$g"
    vec="$work/vectors"; gdir="$rdir/games/g$g"
    [ ! -e "$gdir" ] || rm -rf "$gdir"
    mkdir -p "$vec" "$gdir/decisions" || die "cannot write in $rdir"
    [ -z "$src" ] || cp "$src"/player_*.yaml "$vec"/ 2>/dev/null || true
    set_opponent "$g"
    t0=$EPOCHREALTIME
    local attempt status
    for ((attempt = 1; ; attempt++)); do
      status=0; play_game "$opp" "$src" || status=$?
      ((status == 0)) && break
      # A game that failed (no kick-off in time on a loaded machine, a team that fell over)
      # is played again from the start, with the same seed and vectors, before giving up;
      # not one whose team refused its configuration or a vector file (status 4).
      ((status != 4 && attempt <= retries)) || exit 1
      echo "train.sh: [$name] run $r game $g failed (above); playing it again ($((attempt + 1)) of $((retries + 1)))" >&2
      stop_all
      rm -rf "$vec" "$gdir"; mkdir -p "$vec" "$gdir/decisions" || die "cannot write in $rdir"
      [ -z "$src" ] || cp "$src"/player_*.yaml "$vec"/ 2>/dev/null || true
    done
    if [ "$wss" = on ] && ((g < games)); then
      "$BIN/fuzzball-wss" merge --in "$vec" --out "$vec" >"$gdir/wss.out" 2>&1 ||
        { cat "$gdir/wss.out" >&2; die "run $r game $g: fuzzball-wss failed"; }
    fi
    wall=$(( (${EPOCHREALTIME/[.,]/} - ${t0/[.,]/} + 50000) / 100000 ))   # tenths of a second
    wall="$((wall / 10)).$((wall % 10))"
    summarise_game "$work" "$wall"
    # On disk before the commit: these files only (a whole-filesystem sync took 0.14 s).
    sync "$work/games.csv" "$work/decisions.csv" "$vec" "$vec"/* 2>/dev/null || true
    mv -T "$work" "$rdir/done/g$g" || die "cannot commit $rdir/done/g$g"
    IFS=, read -r _ _ ours theirs _ _ _ _ _ _ _ n mean _ <"$rdir/done/g$g/games.csv"
    progress
    echo "train.sh: [$name] run $r/$runs game $g/$games: Fuzzball $ours - $theirs $opp | reward ${mean:-n/a} ($n decisions) | ${wall} s | $progress_line"
  done
  rm -rf "$rdir/vectors.tmp"; cp -r "$rdir/done/g$games/vectors" "$rdir/vectors.tmp" &&
    rm -rf "$rdir/vectors" && mv "$rdir/vectors.tmp" "$rdir/vectors"
}

# ---- collect: the finished games of every run into OUT/games.csv, OUT/decisions.csv ----
collect() {
  local r g d header_g header_d incomplete=() running=""
  header_g="run,game,our_score,their_score,goal_diff,shots,goals,passes_completed,passes_intercepted,dribbles,possession_share,decisions,mean_reward,wall_s"
  header_d="run,game,cycle,unum,activity,candidate,value,outcome,reward,pass_options,dribble_options,shoot_options,heuristic"
  { echo "$header_g"; for r in $(seq 1 "$runs"); do d=$(done_games "$r"); for ((g = 1; g <= d; g++)); do
      cat "$out/runs/r$r/done/g$g/games.csv"; done; done; } | atomic_write "$out/games.csv"
  { echo "$header_d"; for r in $(seq 1 "$runs"); do d=$(done_games "$r"); for ((g = 1; g <= d; g++)); do
      cat "$out/runs/r$r/done/g$g/decisions.csv"; done; done; } | atomic_write "$out/decisions.csv"
  if [ -s "$out/slurm/jobs" ] && command -v squeue >/dev/null; then
    running=$(squeue -h -r -j "$(paste -sd, "$out/slurm/jobs")" -o '%K %T' 2>/dev/null || true)
  fi
  for r in $(seq 1 "$runs"); do
    d=$(done_games "$r")
    ((d < games)) || continue
    local state="not running"
    if [ -n "$running" ]; then
      state=$(awk -v r="$r" '$1 == r { print tolower($2); f = 1 } END { if (!f) print "no Slurm task" }' <<<"$running")
    elif [ -f "$out/runs/r$r/lock" ] && ! flock -n "$out/runs/r$r/lock" true 2>/dev/null; then
      state="playing now"
    fi
    incomplete+=("run $r: $d/$games games ($state)")
  done
  local rows=$(($(wc -l <"$out/games.csv") - 1))
  echo "train.sh: [$name] collected $rows of $((runs * games)) games into $out/games.csv, $out/decisions.csv"
  if ((${#incomplete[@]})); then
    echo "train.sh: [$name] runs still in progress or stopped (re-run the same command to continue them):"
    printf '  %s\n' "${incomplete[@]}"
  fi
  ((rows == 0)) || "$ROOT/scripts/plot_training.sh" "$out" || echo "train.sh: plots failed (CSVs are complete)" >&2
}

# The command line that plays one run, without its "--run R" (for GNU parallel and Slurm tasks).
run_command() {
  local a=(--runs "$runs" --games "$games" --opponents "$opponent_list" --algorithm "$algorithm"
           --wss "$wss" --out "$out" --seed "$seed" --kickoff-wait "$kickoff_wait" --timeout "$timeout_s"
           --retries "$retries" --name "$name")
  [ -z "$port" ] || a+=(--port "$port")
  ((own_server)) || a+=(--server "$server_bin")
  local l=() o; for o in "${learning_args[@]}"; do l+=("learning::$o"); done
  printf 'FUZZBALL_BIN_DIR=%q %q' "$BIN" "$SELF"; printf ' %q' "${a[@]}" "${server_args[@]}" "${l[@]}"
}

# ---- Slurm: one array job, a task per unfinished run ----
slurm_common=()
slurm_setup() {
  command -v sbatch >/dev/null || die "sbatch not found: --engine slurm needs the Slurm client (Debian slurm-client)"
  [ -z "$partition" ] || slurm_common+=(--partition "$partition")
  [ -z "$time_limit" ] || slurm_common+=(--time "$time_limit")
}
# A task must be able to write OUT: a one-task srun writes a file there, which this machine
# must then see. FUZZBALL_SLURM_PROBE_WAIT (default 300 s) bounds the wait for it.
slurm_check_shared() {
  local probe="$out/slurm/probe.$$.$RANDOM" wait_s=${FUZZBALL_SLURM_PROBE_WAIT:-300} rc=0
  timeout "$wait_s" srun --quiet --job-name fuzzball-probe --ntasks 1 "${slurm_common[@]}" \
    sh -c "hostname > '$probe'" >/dev/null 2>"$out/slurm/probe.err" || rc=$?
  if [ -s "$probe" ]; then rm -f "$probe" "$out/slurm/probe.err"; return 0; fi
  if ((rc == 124)); then
    echo "train.sh: could not check that Slurm tasks can write $out: the probe did not run within $wait_s s; submitting anyway (a task that cannot see $out stops with a message)" >&2
    return 0
  fi
  cat "$out/slurm/probe.err" >&2
  die "$out is not writable from a Slurm task (a probe task could not leave a file there that this machine sees): put --out on a filesystem shared by the nodes and this machine (e.g. an NFS home), not /tmp"
}
slurm_submit() {
  slurm_setup
  mkdir -p "$out/slurm"
  local list; list=$(unfinished_runs | paste -sd, -)
  if [ -z "$list" ]; then echo "train.sh: [$name] every run has finished"; return 0; fi
  slurm_check_shared
  local task="$out/slurm/task.sh" job r
  { echo '#!/usr/bin/env bash'
    echo "# A Slurm array task: run \$SLURM_ARRAY_TASK_ID of $out (written by train.sh)."
    echo "export FUZZBALL_CAMPAIGN_DIR=$(printf %q "$FUZZBALL_CAMPAIGN_DIR") FUZZBALL_CAMPAIGN_TOTAL=$FUZZBALL_CAMPAIGN_TOTAL FUZZBALL_PROGRESS_TTY=0"
    echo "exec env $(run_command) --run \"\$SLURM_ARRAY_TASK_ID\""
  } | atomic_write "$task"
  chmod +x "$task"
  job=$(sbatch --parsable --array="$list" --job-name "fuzzball-$name" --cpus-per-task "$cores_per_game" \
        --output "$out/slurm/%A_%a.out" "${slurm_common[@]}" "${sbatch_args[@]}" "$task") ||
    die "sbatch failed for $out"
  job=${job%%;*}
  echo "$job" >>"$out/slurm/jobs"
  echo "train.sh: [$name] submitted Slurm job $job: runs $list, output $out/slurm/${job}_R.out"
  if ((wait_slurm)); then slurm_wait "$job"; fi
}
slurm_wait() { # JOB...: until none of their tasks is pending or running
  local ids; ids=$(IFS=,; echo "$*")
  while [ -n "$(squeue -h -j "$ids" -o %i 2>/dev/null)" ]; do sleep 2; done
}

case "$mode" in
  prepare) prepare ;;
  print-jobs) for r in $(unfinished_runs); do echo "exec setpriv --pdeathsig TERM env $(run_command) --run $r"; done ;;
  run) check_settings; init_campaign; trap 'stop_all; echo "train.sh: run $only_run stopped" >&2; exit 130' INT TERM
       play_run "$only_run" ;;
  collect) collect ;;
  all)
    prepare
    init_campaign
    if [ "$engine" = slurm ]; then
      slurm_submit || exit 1
      if ((wait_slurm)); then collect; else echo "train.sh: when the tasks are done, add --collect to this command for the CSVs and plots"; fi
      exit 0
    fi
    command -v parallel >/dev/null || "$ROOT/scripts/ensure_packages.sh" parallel || die "GNU parallel not found (Debian parallel)"
    pending=$(unfinished_runs | wc -l)
    echo "train.sh: [$name] $runs run(s) x $games game(s), $algorithm, WSS $wss, opponents ${opponent_list} -> $out ($pending run(s) to play, $jobs at once)"
    status=0
    if ((pending)); then
      # Workers and parallel get TERM when their parent dies (even by kill -9), and stop their games.
      for r in $(unfinished_runs); do echo "exec setpriv --pdeathsig TERM env $(run_command) --run $r"; done |
        setpriv --pdeathsig TERM parallel --jobs "$jobs" --line-buffer --halt now,fail=1 || status=1
    fi
    collect
    ((status == 0)) || die "[$name] stopped: a run failed (see above); re-run the same command to continue"
    ;;
esac
