#!/usr/bin/env bash
# Renders a moment of a game log (or a strip of moments, or heat maps) to PNG
# with the viewer's drawing code in headless Chromium.
# Usage: scripts/snapshot.sh LOG.rcg --cycle N --out FILE.png [--strip goals] [--heatmap]
#        (scripts/snapshot.sh --help lists every option)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1
if ! command -v node >/dev/null 2>&1; then
  echo "snapshot.sh: node (Node.js 18 or newer) is required" >&2
  exit 1
fi
if [ ! -x /usr/bin/chromium ] || [ ! -d "$here/../viewer/node_modules/playwright-core" ]; then
  "$here/setup_viewer.sh"
fi
exec node "$here/../viewer/snapshot.mjs" "$@"
