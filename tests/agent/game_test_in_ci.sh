#!/usr/bin/env bash
# agent_game_test with its binaries missing (FUZZBALL_BIN_DIR pointing at an empty folder):
# under CI=true both whole games fail, naming the missing binary; outside CI they are skipped
# with the same message and the run passes.
#   game_test_in_ci.sh AGENT_GAME_TEST_BINARY
set -uo pipefail
TEST_BIN=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; cat "$work/out" 2>/dev/null; exit 1; }

code=0
env CI=true FUZZBALL_BIN_DIR="$work/no-bin" "$TEST_BIN" >"$work/out" 2>&1 || code=$?
((code != 0)) || fail "CI=true: the whole games passed without their binaries"
failed=$(grep -o '^\[  FAILED  \] WholeGame\.[A-Za-z]*' "$work/out" | sort -u | wc -l)
((failed == 2)) || fail "CI=true: $failed whole games failed, expected both"
grep -q "$work/no-bin/fuzzball-server is not built" "$work/out" || fail "CI=true: the missing binary is not named"
grep -q '^\[  SKIPPED \]' "$work/out" && fail "CI=true: a whole game was skipped"

code=0
env -u CI FUZZBALL_BIN_DIR="$work/no-bin" "$TEST_BIN" >"$work/out" 2>&1 || code=$?
((code == 0)) || fail "outside CI: exit status $code, expected 0 (skipped)"
skipped=$(grep -o '^\[  SKIPPED \] WholeGame\.[A-Za-z]*' "$work/out" | sort -u | wc -l)
((skipped == 2)) || fail "outside CI: $skipped whole games skipped, expected both"
grep -q "$work/no-bin/fuzzball-server is not built" "$work/out" || fail "outside CI: the skip does not name the binary"
echo "PASS: missing binaries fail both whole games under CI=true (naming them) and skip them outside CI"
