#!/usr/bin/env bash
# Every libFuzzer target (fuzz/*_fuzz.cpp) for a bounded number of inputs and time from its
# seed corpus, with a fixed seed (the same inputs every run),
# built with clang, ASan and UBSan in build-fuzz/. CI (.ci/run) runs it after the sanitized
# tests; a crash, a sanitizer report or a broken invariant fails it and leaves the input
# (crash-*) in build-fuzz/findings/. The long runs and their figures: docs/development.md.
#   [FUZZBALL_FUZZ_RUNS=50000] [FUZZBALL_FUZZ_SECONDS=30] scripts/test_fuzz.sh [SHARED_DIR]
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${FUZZBALL_FUZZ_BUILD:-$ROOT/build-fuzz}
RUNS_EACH=${FUZZBALL_FUZZ_RUNS:-50000}
SECONDS_EACH=${FUZZBALL_FUZZ_SECONDS:-30}
SHARED=${1:-${FUZZBALL_SHARED_DIR:-$ROOT/../shared}}
FUZZBALL_NO_VIEWER=1 "$ROOT/scripts/setup.sh" --no-build  # packages only (clang, libFuzzer)

mkdir -p "$BUILD"
if ! cmake -S "$ROOT" -B "$BUILD" -DFUZZBALL_FUZZ=ON -DFUZZBALL_BUILD_TESTS=OFF \
     -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFUZZBALL_WERROR=OFF \
     "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" \
     "-DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined" \
     >"$BUILD/configure.log" 2>&1; then
  cat "$BUILD/configure.log"
  echo "test_fuzz: cmake configure failed (log: $BUILD/configure.log)" >&2
  exit 1
fi
TARGETS=(sexp_fuzz message_parser_fuzz command_parser_fuzz vector_file_fuzz team_config_fuzz)
if ! cmake --build "$BUILD" -j"$(nproc)" --target "${TARGETS[@]}" >"$BUILD/build.log" 2>&1; then
  grep -E "error|Error" "$BUILD/build.log" | head -40 >&2 || true
  echo "test_fuzz: build failed (full log: $BUILD/build.log)" >&2
  exit 1
fi
"$ROOT/fuzz/make_corpus.sh" "$SHARED" "$BUILD/corpus"

# target, then its extra libFuzzer options and seed folders (under corpus/)
declare -A SEEDS=(
  [sexp_fuzz]="-max_len=8192 -dict=corpus/messages.dict sexp"
  [message_parser_fuzz]="-max_len=8192 -dict=corpus/messages.dict messages rcg"
  [command_parser_fuzz]="-max_len=8192 -dict=corpus/messages.dict sexp"
  [vector_file_fuzz]="-max_len=16384 vectors"
  [team_config_fuzz]="-max_len=16384 -dict=corpus/config.dict config"
)
cd "$BUILD"
mkdir -p findings
failed=()
for t in "${TARGETS[@]}"; do
  read -r -a spec <<<"${SEEDS[$t]}"
  opts=() dirs=()
  for s in "${spec[@]}"; do
    if [[ $s == -* ]]; then opts+=("$s"); else dirs+=("corpus/$s"); fi
  done
  work="work/$t"
  log="findings/$t.log"
  # A fresh work/ folder each time, so the same seed gives the same inputs; the seeds stay.
  rm -rf "$work" && mkdir -p "$work"
  if ./bin/"$t" -seed=1 -runs="$RUNS_EACH" -max_total_time="$SECONDS_EACH" -print_final_stats=1 \
       -artifact_prefix=findings/ "${opts[@]}" "$work" "${dirs[@]}" >"$log" 2>&1; then
    runs=$(awk '/stat::number_of_executed_units/ { print $2 }' "$log")
    secs=$(awk '/stat::average_exec_per_sec/ { print $2 }' "$log")
    echo "test_fuzz: $t: ${runs:-?} inputs (${secs:-?} a second), no finding"
  else
    tail -30 "$log" >&2
    echo "test_fuzz: $t FAILED (log: $BUILD/$log; the input is findings/crash-* or leak-*)" >&2
    failed+=("$t")
  fi
done
if ((${#failed[@]})); then
  echo "test_fuzz: ${#failed[@]} target(s) failed: ${failed[*]}" >&2
  exit 1
fi
