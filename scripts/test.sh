#!/usr/bin/env bash
# Builds (via setup.sh) and runs every test: all CTest suites (C++ unit, conformance against
# the rcssserver recordings in ../shared, end-to-end), including the browser viewer's tests.
#   scripts/test.sh [ctest arguments, e.g. -R core_]
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$ROOT/scripts/setup.sh"
# The tests see the shipped configuration, never the developer's ~/.config/fuzzball.
XDG_CONFIG_HOME=$(mktemp -d)
export XDG_CONFIG_HOME
trap 'rm -rf "$XDG_CONFIG_HOME"' EXIT
cd "$ROOT/build"
ctest --output-on-failure -j"$(nproc)" --timeout 900 "$@"
