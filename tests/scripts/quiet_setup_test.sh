#!/usr/bin/env bash
# Nothing missing, nothing said: scripts/setup.sh --no-build (the package check every script
# runs first; the viewer's part left out, it may need the network), scripts/ensure_packages.sh
# (experiment.sh's checks for python3-yaml and GNU parallel) and experiment.sh itself (its
# package checks, then collecting a campaign that has played nothing: only its own report
# lines on stdout, nothing on stderr) when every package is installed. Run where setup.sh has
# installed them (CI: .ci/run).
#   quiet_setup_test.sh SOURCE_DIR BIN_DIR
set -uo pipefail
SRC=$1 BIN=$2
fail() { echo "FAIL: $*"; exit 1; }
out=$(FUZZBALL_NO_VIEWER=1 "$SRC/scripts/setup.sh" --no-build 2>&1) || fail "setup.sh --no-build failed: $out"
[ -z "$out" ] || fail "setup.sh --no-build printed: $out"
out=$("$SRC/scripts/ensure_packages.sh" python3 python3-yaml parallel 2>&1) || fail "ensure_packages.sh failed: $out"
[ -z "$out" ] || fail "ensure_packages.sh printed: $out"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/fuzzball-quiet-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
printf '%s\n' 'defaults: {runs: 1, games: 1, seed: 1, algorithm: phc, wss: off, opponents: [baseline], server: fuzzball-server}' \
  'series: {a: {}}' >"$tmp/c.yaml"
FUZZBALL_BIN_DIR="$BIN" "$SRC/scripts/experiment.sh" --collect --spec "$tmp/c.yaml" --out "$tmp/x" \
  >"$tmp/out" 2>"$tmp/err" || fail "experiment.sh --collect failed: $(cat "$tmp/out" "$tmp/err")"
[ ! -s "$tmp/err" ] || fail "experiment.sh printed on stderr: $(cat "$tmp/err")"
# Its own lines only: train.sh's collection of series a (indented run list) and the report.
other=$(grep -v -E '^(train\.sh: \[a\] |experiment\.sh: wrote |  run 1: )' "$tmp/out")
[ -z "$other" ] || fail "experiment.sh printed: $other"
grep -q "^experiment.sh: wrote $tmp/x/report.md" "$tmp/out" || fail "no report: $(cat "$tmp/out")"
echo "PASS: setup.sh --no-build, ensure_packages.sh and experiment.sh are quiet with nothing missing"
