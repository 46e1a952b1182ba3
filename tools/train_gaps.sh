#!/usr/bin/env bash
# The dead time between the games of each run of a train.sh output folder, from the
# timestamps fuzzball-server writes (server.out) and the file time of games/gG/seed
# (written just before game g's server starts). One line per pair of games:
#   run game->next  exit->server  server->connected  connected->kick-off  total(exit->kick-off)
#   tools/train_gaps.sh OUT
set -euo pipefail
out=${1:?usage: train_gaps.sh TRAIN_OUTPUT_FOLDER}
stamp() { # FILE PATTERN -> seconds since the epoch (UTC) of the first line that has PATTERN
  TZ=UTC awk -v pat="$2" 'index($0, pat) {
      split(substr($1, 2) " " substr($2, 1, length($2) - 1), t, /[-: ]/)
      printf "%.3f\n", mktime(t[1] " " t[2] " " t[3] " " t[4] " " t[5] " 0") + t[6]; exit }' "$1"
}
printf '%-4s %-6s %12s %17s %20s %8s\n' run games 'exit->server' 'server->connected' 'connected->kick-off' 'total'
for rdir in "$out"/runs/r*; do
  r=${rdir##*/r}
  g=1
  while [ -f "$rdir/games/g$((g + 1))/server.out" ]; do
    next=$rdir/games/g$((g + 1))
    over=$(stamp "$rdir/games/g$g/server.out" "Game Over")
    start=$(stat -c %.9Y "$next/seed")
    conn=$(stamp "$next/server.out" "players connected after")
    kick=$(stamp "$next/server.out" "Kick-off at time 0")
    awk -v r="$r" -v g="$g" -v o="$over" -v s="$start" -v c="$conn" -v k="$kick" 'BEGIN {
      printf "%-4s %-6s %12.2f %17.2f %20.2f %8.2f\n", r, g "->" g + 1, s - o, c - s, k - c, k - o }'
    g=$((g + 1))
  done
done
