#!/usr/bin/env bash
# Installs what the browser viewer's tests and snapshot tool need: Debian's
# chromium (for headless rendering) and viewer/node_modules (playwright-core,
# from viewer/package-lock.json). Idempotent and quiet when nothing is missing.
# Never downloads a browser of its own: PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
viewer="$here/../viewer"
export PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1
status=0

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"
  elif command -v sudo >/dev/null 2>&1; then sudo -n "$@"
  else return 1
  fi
}

if [ ! -x /usr/bin/chromium ]; then
  echo "setup_viewer: installing Debian's chromium" >&2
  export DEBIAN_FRONTEND=noninteractive
  log="$(mktemp)"
  if ! as_root apt-get install -y -q --no-install-recommends chromium >"$log" 2>&1; then
    # most likely no package lists yet: fetch them once and try again
    as_root apt-get update -q >>"$log" 2>&1 || true
    as_root apt-get install -y -q --no-install-recommends chromium >>"$log" 2>&1 || true
  fi
  if [ ! -x /usr/bin/chromium ]; then
    # not fatal: the browser tests skip themselves with a message
    echo "setup_viewer: WARNING: could not install chromium; browser tests will be skipped" >&2
    tail -n 5 "$log" >&2 || true
  fi
  rm -f "$log"
fi

if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  # Only when missing: a machine may carry another Node.js build that apt must not replace.
  echo "setup_viewer: installing Debian's nodejs and npm" >&2
  export DEBIAN_FRONTEND=noninteractive
  as_root apt-get install -y -q nodejs npm >/dev/null 2>&1 ||
    { as_root apt-get update -q >/dev/null 2>&1 || true; as_root apt-get install -y -q nodejs npm >/dev/null 2>&1 || true; }
fi

if ! command -v npm >/dev/null 2>&1; then
  echo "setup_viewer: WARNING: npm not found; cannot install viewer/node_modules" >&2
  exit "$status"
fi

# npm ci when node_modules is missing or package-lock.json changed since the last install
stamp="$viewer/node_modules/.fuzzball-lock.sha256"
want="$(sha256sum "$viewer/package-lock.json" | cut -d' ' -f1)"
if [ ! -d "$viewer/node_modules" ] || [ "$(cat "$stamp" 2>/dev/null || true)" != "$want" ]; then
  echo "setup_viewer: npm ci in viewer/" >&2
  log="$(mktemp)"
  if (cd "$viewer" && npm ci --no-audit --no-fund --loglevel=error) >"$log" 2>&1; then
    echo "$want" >"$stamp"
  else
    echo "setup_viewer: WARNING: npm ci failed in viewer/:" >&2
    tail -n 20 "$log" >&2 || true
    status=1
  fi
  rm -f "$log"
fi
exit "$status"
