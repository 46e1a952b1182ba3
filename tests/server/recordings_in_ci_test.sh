#!/usr/bin/env bash
# The recording-based tests with the shared folder missing (FUZZBALL_SHARED_DIR pointing at
# an empty folder): under CI=true the physics replay's tests all fail and the conformance
# replay exits 1, each naming the missing folder; outside CI they skip (gtest: SKIPPED,
# conformance.py: 77) with the same message.
#   recordings_in_ci_test.sh REPLAY_TEST_BINARY PYTHON CONFORMANCE_PY SERVER_BINARY
set -uo pipefail
REPLAY=$1 PYTHON=$2 CONFORMANCE=$3 SERVER=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; tail -n 20 "$work/out" 2>/dev/null; exit 1; }
missing="$work/no-shared/rcss-traces not found"

code=0
env CI=true FUZZBALL_SHARED_DIR="$work/no-shared" "$REPLAY" >"$work/out" 2>&1 || code=$?
((code != 0)) || fail "CI=true: the replay passed without its recordings"
total=$(grep -c '^\[ RUN      \]' "$work/out")
failed=$(grep -c -E '^\[  FAILED  \] .* \([0-9]+ ms\)$' "$work/out")
((total > 0 && failed == total)) || fail "CI=true: $failed of $total replay tests failed, expected all"
grep -q "$missing" "$work/out" || fail "CI=true: the missing folder is not named"
grep -q '^\[  SKIPPED \]' "$work/out" && fail "CI=true: a replay test was skipped"

code=0
env -u CI FUZZBALL_SHARED_DIR="$work/no-shared" "$REPLAY" >"$work/out" 2>&1 || code=$?
((code == 0)) || fail "outside CI: exit status $code, expected 0 (skipped)"
skipped=$(grep -c -E '^\[  SKIPPED \] .* \([0-9]+ ms\)$' "$work/out")
((skipped == total)) || fail "outside CI: $skipped of $total replay tests skipped, expected all"
grep -q "$missing" "$work/out" || fail "outside CI: the skip does not name the folder"

code=0
env CI=true FUZZBALL_SHARED_DIR="$work/no-shared" "$PYTHON" "$CONFORMANCE" --server "$SERVER" dash_straight \
  >"$work/out" 2>&1 || code=$?
((code == 1)) || fail "CI=true: conformance.py exit status $code, expected 1"
grep -q "^FAIL: $missing" "$work/out" || fail "CI=true: conformance.py does not name the folder"
code=0
env -u CI FUZZBALL_SHARED_DIR="$work/no-shared" "$PYTHON" "$CONFORMANCE" --server "$SERVER" dash_straight \
  >"$work/out" 2>&1 || code=$?
((code == 77)) || fail "outside CI: conformance.py exit status $code, expected 77 (skipped)"
grep -q "^SKIP: $missing" "$work/out" || fail "outside CI: conformance.py does not name the folder"
echo "PASS: without the recordings the replay ($total tests) and conformance.py fail under CI=true, naming the folder, and skip outside CI"
