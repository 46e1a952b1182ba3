# Helpers of the training-script tests (sourced). fail/pass print the plain verdict line.
fail() { echo "FAIL: $*"; exit 1; }

# Every process whose command line mentions $1 (the test's own temporary folder).
procs_of() { pgrep -f -- "$1" 2>/dev/null | grep -vx "$$" || true; }

# Waits up to $2 s until no process of folder $1 is left; fails naming them otherwise.
expect_no_procs() {
  local i left
  for ((i = 0; i < $2 * 10; i++)); do
    left=$(procs_of "$1"); [ -z "$left" ] && return 0; sleep 0.1
  done
  ps -o pid,ppid,args -p "$(echo $left | tr ' ' ,)" >&2 || true
  fail "processes of the cut-off campaign still run after $2 s: $left"
}

# Waits up to $2 s (a whole number) until some game ($3, default any: g2 = the second game)
# of series folder(s) $1 (a glob) that is
# not committed yet is under way but far from its end: its game log holds 60-400 kB of a
# 200-cycle game's ~620 kB (about cycles 30-130); prints that game's folder.
wait_mid_game() {
  local i d g size
  for ((i = 0; i < $2 * 10; i++)); do
    for d in $1/runs/r*/games/${3:-g*}; do
      [ -d "$d" ] || continue
      g=${d##*/g}
      [ -d "${d%/games/*}/done/g$g" ] && continue
      size=$(cat "$d"/*.rcg 2>/dev/null | wc -c)
      if ((size >= 60000 && size <= 400000)); then echo "$d"; return 0; fi
    done
    sleep 0.1
  done
  return 1
}

# The pids of process $1 and all its descendants (nothing when $1 is not a live process
# above 1); never the calling shell.
tree_of() {
  [[ "${1:-}" =~ ^[0-9]+$ ]] && (($1 > 1)) && kill -0 "$1" 2>/dev/null || return 0
  ps -e -o pid=,ppid= | awk -v root="$1" -v self="$$" '
    { parent[$1] = $2 }
    END { keep[root] = 1; changed = 1
          while (changed) { changed = 0
            for (p in parent) if (!(p in keep) && (parent[p] in keep)) { keep[p] = 1; changed = 1 } }
          for (p in keep) if (p != self && p > 1) print p }'
}

# Checks series folder $1 after a finished campaign of $2 runs x $3 games: games.csv has each
# (run, game) exactly once, decisions.csv has as many rows per game as games.csv counts, and
# every run's vectors counted all games.
check_series() {
  local dir=$1 runs=$2 games=$3 r g rows
  [ -f "$dir/games.csv" ] || fail "$dir/games.csv missing"
  rows=$(tail -n +2 "$dir/games.csv" | wc -l)
  ((rows == runs * games)) || fail "$dir/games.csv has $rows rows, expected $((runs * games))"
  for ((r = 1; r <= runs; r++)); do for ((g = 1; g <= games; g++)); do
    local n; n=$(awk -F, -v r=$r -v g=$g 'NR > 1 && $1 == r && $2 == g' "$dir/games.csv" | wc -l)
    ((n == 1)) || fail "$dir/games.csv: run $r game $g appears $n times"
  done; done
  awk -F, 'NR > 1 && (NF != 14 || $13 == "") { bad = 1 } END { exit bad }' "$dir/games.csv" ||
    fail "$dir/games.csv: a row is not complete"
  awk -F, 'FNR == 1 { next } NR == FNR { want[$1 "," $2] = $12; next }
           { got[$1 "," $2]++ }
           END { for (k in want) if (got[k] != want[k]) { print "game " k ": " got[k] + 0 " decision rows, games.csv says " want[k]; bad = 1 }
                 for (k in got) if (!(k in want)) { print "decision rows of unknown game " k; bad = 1 }
                 exit bad }' "$dir/games.csv" "$dir/decisions.csv" || fail "$dir/decisions.csv does not match games.csv"
  for ((r = 1; r <= runs; r++)); do
    local c; c=$(ls "$dir/runs/r$r/vectors"/player_*.yaml 2>/dev/null | wc -l)
    ((c == 10)) || fail "$dir/runs/r$r/vectors: $c vector files, expected 10"
    grep -h '^games:' "$dir/runs/r$r/vectors"/player_*.yaml | grep -qv "games: $games" &&
      fail "$dir/runs/r$r: some player did not count $games games (a game counted twice or lost)"
  done
  return 0
}
