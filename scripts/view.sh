#!/usr/bin/env bash
# Serves the browser replay viewer and a game log on 127.0.0.1 and prints the
# URL to open. Usage: scripts/view.sh [LOG.rcg[.gz]] [--port N]   (Ctrl-C stops)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
if ! command -v node >/dev/null 2>&1; then
  echo "view.sh: node (Node.js 18 or newer) is required" >&2
  exit 1
fi
# exec: Ctrl-C goes straight to the server, which closes and exits 0
exec node "$here/../viewer/serve.mjs" "$@"
