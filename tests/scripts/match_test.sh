#!/usr/bin/env bash
# scripts/match.sh from the checkout, as a user runs it (the README's command), for a short
# game against the scripted baseline and against a second Fuzzball: it exits 0, prints the
# final score at the last cycle of the two 100-cycle halves, and the game log it names exists
# and holds both teams. The build's binaries are used (FUZZBALL_BIN_DIR): nothing is built.
#   match_test.sh SOURCE_DIR BIN_DIR
set -uo pipefail
SRC=$1 BIN=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; cat "$work/out" "$work/err" 2>/dev/null | tail -n 30; exit 1; }

port=$(python3 -c '
import random, socket
for _ in range(200):
    p = random.randint(20000, 60000)
    try:
        for q in (p, p + 1, p + 2):
            s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM); s.bind(("127.0.0.1", q)); s.close()
        print(p); break
    except OSError:
        pass')
[ -n "$port" ] || fail "no free UDP port triple"
# One short game per opponent kind: the scripted baseline, and a second Fuzzball.
play() { # OPPONENT THEIR_NAME
  local code=0 line log
  rm -rf "$work/logs"
  FUZZBALL_BIN_DIR="$BIN" "$SRC/scripts/match.sh" --opponent "$1" --port "$port" --seed 3 \
    --log-dir "$work/logs" --timeout 240 server::half_time=10 server::nr_extra_halfs=0 \
    server::penalty_shoot_outs=false >"$work/out" 2>"$work/err" || code=$?
  ((code == 0)) || fail "match.sh --opponent $1: exit status $code"
  line=$(grep '^Final score' "$work/out") || fail "--opponent $1: no final score printed"
  [[ $line =~ ^Final\ score\ \(cycle\ 200\):\ Fuzzball\ [0-9]+\ -\ [0-9]+\ $2$ ]] ||
    fail "--opponent $1: unexpected score line: $line"
  log=$(sed -n 's/^Game log: //p' "$work/out")
  [ -n "$log" ] && [ -s "$log" ] || fail "--opponent $1: the game log '$log' it names does not exist"
  [[ $log == "$work/logs/"* ]] || fail "--opponent $1: the game log $log is not in --log-dir"
  grep -q "^(team 200 Fuzzball $2 " "$log" || fail "$log does not end at cycle 200 with both teams"
  echo "--opponent $1: $line"
}
play baseline Baseline
play self Fuzzball2
echo "PASS: match.sh played a short game against each opponent kind"
