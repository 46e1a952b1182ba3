#!/usr/bin/env bash
# A seeded train.sh campaign gives the same games with --jobs 1 and --jobs 2 (docs/training.md,
# Determinism): 2 runs x 2 games of 200 cycles against the baseline, played once one run after
# the other and once both runs at once. games.csv (all columns but wall_s, the wall time),
# decisions.csv and every game log (but its result line, which carries the start time) must
# be the same.
#   train_determinism_test.sh SOURCE_DIR BIN_DIR
set -uo pipefail
src=$1 bin=$2
. "$src/tests/scripts/lib.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

for jobs in 1 2; do
  env FUZZBALL_BIN_DIR="$bin" "$src/scripts/train.sh" --runs 2 --games 2 --seed 5 --jobs "$jobs" \
    --out "$work/jobs$jobs" server::half_time=10 server::kick_off_wait=10 >"$work/jobs$jobs.log" 2>&1 ||
    { tail -n 30 "$work/jobs$jobs.log"; fail "train.sh --jobs $jobs failed"; }
  check_series "$work/jobs$jobs" 2 2
done
cut -d, -f1-13 "$work/jobs1/games.csv" >"$work/games1.csv"
cut -d, -f1-13 "$work/jobs2/games.csv" >"$work/games2.csv"
if ! cmp -s "$work/games1.csv" "$work/games2.csv"; then
  diff "$work/games1.csv" "$work/games2.csv"
  fail "games.csv differs between --jobs 1 and --jobs 2 (wall_s left out)"
fi
cmp -s "$work/jobs1/decisions.csv" "$work/jobs2/decisions.csv" ||
  { diff "$work/jobs1/decisions.csv" "$work/jobs2/decisions.csv" | head; fail "decisions.csv differs"; }
for r in 1 2; do for g in 1 2; do
  a=$(ls "$work/jobs1/runs/r$r/games/g$g"/*.rcg) b=$(ls "$work/jobs2/runs/r$r/games/g$g"/*.rcg)
  grep -q 'players connected after' "$work/jobs1/runs/r$r/games/g$g/server.out" ||
    fail "run $r game $g: not all 22 players connected within the server's wait"
  # The logged parameters name the game's folder and port, which differ: compare the rest.
  diff <(grep -a -v '^(server_param \|(result ' "$a") <(grep -a -v '^(server_param \|(result ' "$b") >/dev/null ||
    fail "run $r game $g: the game logs of --jobs 1 and --jobs 2 differ"
done; done
echo "PASS: --jobs 1 and --jobs 2 played the same 4 games: $(tail -n +2 "$work/games1.csv" | cut -d, -f1-4 | tr '\n' ' ')"
