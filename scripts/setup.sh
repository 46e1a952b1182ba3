#!/usr/bin/env bash
# Installs the Debian packages Fuzzball needs (only the missing ones; quiet when none are
# missing) and builds everything (Release) into build/. Every other script calls this first,
# so a fresh Debian 12 machine needs nothing else.
#   scripts/setup.sh [--no-build]
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

PACKAGES=(
  cmake g++ make pkg-config ccache python3        # toolchain; python3 runs the trace driver
  libboost-dev                                     # Boost.Asio (UDP)
  libeigen3-dev libyaml-cpp-dev libspdlog-dev      # geometry, config, logging
  nlohmann-json3-dev libcli11-dev zlib1g-dev       # JSON, command lines, gzip logs
  libgtest-dev libgmock-dev libbenchmark-dev       # tests and benchmarks
  clang libclang-rt-14-dev                         # libFuzzer targets (fuzz/)
  gnuplot-nox                                      # PNG plots of results
  parallel python3-yaml                            # training campaigns: local fan-out, campaign files
  slurm-wlm munge                                  # --engine slurm, and its one-node test cluster
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing Debian packages: ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi

# The browser viewer brings its own (Chromium from Debian, playwright-core from npm).
if [ -x "$ROOT/scripts/setup_viewer.sh" ] && [ "${FUZZBALL_NO_VIEWER:-0}" != 1 ]; then
  "$ROOT/scripts/setup_viewer.sh" || echo "setup: the viewer's setup is incomplete; its browser tests will say why" >&2
fi

if [ "${1:-}" = "--no-build" ]; then exit 0; fi

BUILD="$ROOT/build"
mkdir -p "$BUILD"
if ! cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DFUZZBALL_WERROR=ON \
     >"$BUILD/configure.log" 2>&1; then
  cat "$BUILD/configure.log"
  echo "setup: cmake configure failed (log: $BUILD/configure.log)" >&2
  exit 1
fi
if ! cmake --build "$BUILD" -j"$(nproc)" >"$BUILD/build.log" 2>&1; then
  grep -E "error|Error" "$BUILD/build.log" | head -40 >&2 || true
  echo "setup: build failed (full log: $BUILD/build.log)" >&2
  exit 1
fi
echo "setup: build ok ($BUILD/bin)"
