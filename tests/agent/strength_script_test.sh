#!/usr/bin/env bash
# scripts/strength.sh against the scripted baseline in a short game (server::half_time=20,
# 400 cycles): the CSV has one row of sane figures and the summary names them all.
set -euo pipefail
BIN=${1:?usage: strength_script_test.sh BIN_DIR}
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
log="$out/strength.txt"
"$ROOT/scripts/strength.sh" --opponent baseline --games 1 --seed 3 --bin-dir "$BIN" \
  --out "$out/run" --port 7100 --no-heatmap --timeout 500 server::half_time=20 | tee "$log"
fail() { echo "strength_script_test: $*" >&2; exit 1; }
for want in "game 1/1:" "goal difference: mean" "shots:" "save rate" "possession" "clumps" \
            "stamina"; do
  grep -q "$want" "$log" || fail "the output lacks '$want'"
done
csv="$out/run/games.csv"
[ "$(wc -l <"$csv")" -eq 2 ] || fail "games.csv should have a header and one row"
python3 - "$csv" <<'PY'
import csv, sys
row = next(csv.DictReader(open(sys.argv[1])))
assert row["us"] == "Fuzzball" and row["them"] == "Baseline", row
assert int(row["cycles"]) >= 390, row["cycles"]
assert 0.0 <= float(row["possession"]) <= 1.0
thirds = sum(float(row[k]) for k in ("ball_own_third", "ball_mid_third", "ball_their_third"))
assert abs(thirds - 1.0) < 0.02, thirds
assert int(row["shots_for"]) >= int(row["on_target_for"]) >= 0
assert int(row["saves"]) <= int(row["on_target_against"])
# Against the scripted baseline we score, even in 400 cycles.
assert int(row["goals_for"]) > int(row["goals_against"]), row
PY
echo "strength_script_test: ok"
