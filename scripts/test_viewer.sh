#!/usr/bin/env bash
# Runs the browser viewer's tests with Node's test runner: the .rcg parser
# against the recorded rcssserver logs in ../shared/rcss-traces, the HTTP
# server and scripts/view.sh, the snapshot tool, and an end-to-end test of the
# page in headless Chromium (skipped with a message where Chromium cannot be
# installed). Writes build/artifacts/viewer.png.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
viewer="$here/../viewer"
export PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1
if ! command -v node >/dev/null 2>&1; then
  echo "test_viewer.sh: node is required" >&2
  exit 1
fi
# a failed npm ci leaves the browser tests to skip themselves with a message
"$here/setup_viewer.sh" || echo "test_viewer.sh: setup incomplete; some tests will be skipped" >&2
rm -rf "$here/../build/tmp/viewer-tests"   # pictures and logs of the previous run
cd "$viewer"
exec node --test --test-concurrency=2 --test-timeout=60000 test/*.test.mjs
