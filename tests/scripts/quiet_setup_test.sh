#!/usr/bin/env bash
# Nothing missing, nothing said: scripts/setup.sh --no-build (the package check every script
# runs first; the viewer's part left out, it may need the network) and
# scripts/ensure_packages.sh (experiment.sh's check for python3-yaml) print nothing and exit 0
# when every package is installed. Run where setup.sh has installed them (CI: .ci/run).
#   quiet_setup_test.sh SOURCE_DIR
set -uo pipefail
SRC=$1
fail() { echo "FAIL: $*"; exit 1; }
out=$(FUZZBALL_NO_VIEWER=1 "$SRC/scripts/setup.sh" --no-build 2>&1) || fail "setup.sh --no-build failed: $out"
[ -z "$out" ] || fail "setup.sh --no-build printed: $out"
out=$("$SRC/scripts/ensure_packages.sh" python3 python3-yaml 2>&1) || fail "ensure_packages.sh failed: $out"
[ -z "$out" ] || fail "ensure_packages.sh printed: $out"
echo "PASS: setup.sh --no-build and ensure_packages.sh are quiet with nothing missing"
