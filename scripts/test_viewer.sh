#!/usr/bin/env bash
# Runs the browser viewer's tests with Node's test runner: the .rcg parser
# against the recorded rcssserver logs in ../shared/rcss-traces (FUZZBALL_SHARED_DIR
# overrides), the HTTP server and scripts/view.sh, the snapshot tool, and an
# end-to-end test of the page in headless Chromium. Writes build/artifacts/viewer.png.
# A test that cannot run (no recordings, no browser) is skipped with its reason and the
# run exits 77 (CTest: Skipped); in CI (CI=true) it fails instead, and so does a failed
# setup_viewer.sh.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
viewer="$here/../viewer"
export PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1
in_ci=false
case "$(printf '%s' "${CI:-}" | tr '[:upper:]' '[:lower:]')" in true | 1 | yes) in_ci=true ;; esac
if ! command -v node >/dev/null 2>&1; then
  echo "test_viewer.sh: node is required" >&2
  exit 1
fi
if ! "$here/setup_viewer.sh"; then
  if $in_ci; then
    echo "test_viewer.sh: FAIL: scripts/setup_viewer.sh failed (CI: the viewer tests must run)" >&2
    exit 1
  fi
  echo "test_viewer.sh: setup incomplete; tests that need it will be skipped" >&2
fi
tmp="$here/../build/tmp/viewer-tests"
rm -rf "$tmp"   # pictures and logs of the previous run
mkdir -p "$tmp"
tap="$tmp/results.tap"
cd "$viewer"
status=0
node --test --test-concurrency=2 --test-timeout=60000 \
  --test-reporter=spec --test-reporter-destination=stdout \
  --test-reporter=tap --test-reporter-destination="$tap" test/*.test.mjs || status=$?
if [ "$status" -ne 0 ]; then exit "$status"; fi
# gatedTest (test/helpers.mjs) marks the tests that could not run here
unavailable=$(grep -c '# SKIP cannot run here:' "$tap" || true)
if [ "$unavailable" -gt 0 ]; then
  echo "test_viewer.sh: $unavailable test(s) could not run here (see '# SKIP cannot run here:' above)" >&2
  exit 77
fi
