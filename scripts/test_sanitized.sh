#!/usr/bin/env bash
# Tests of the lower layers once more, built with AddressSanitizer and UndefinedBehavior-
# Sanitizer (-DFUZZBALL_SANITIZE=address,undefined) in build-asan/: only the targets those
# tests need are built. CI (.ci/run) runs it after scripts/test.sh with the default layers;
# docs/development.md has what each costs.
#   [FUZZBALL_SANITIZED_LAYERS="core learning worldmodel server server_games"] scripts/test_sanitized.sh [ctest arguments]
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${FUZZBALL_ASAN_BUILD:-$ROOT/build-asan}
FUZZBALL_NO_VIEWER=1 "$ROOT/scripts/setup.sh" --no-build  # packages only

# The test programs of each layer, and the programs their tests run. CI runs the layers in
# FUZZBALL_SANITIZED_LAYERS (default below: what fits CI's time budget, measured in
# docs/development.md); any of core, learning, worldmodel, server, server_games. `server` is
# the server's tests without its whole games (server_game_*, server_log_Rcg.*: each plays
# one or more games in the process), which `server_games` adds.
declare -A LAYER_TARGETS=(
  [core]="core_sexp_test core_params_test core_messages_test core_team_say_test core_malformed_test
          core_trace_walk_test core_rcg_test"
  [learning]="learning_fsa_test learning_update_test learning_vector_file_test learning_wss_test
              learning_tileworld_test fuzzball_wss fuzzball_tileworld"
  [worldmodel]="worldmodel_accuracy_test worldmodel_unit_test"
  [server]="fuzzball_server_tests fuzzball_referee_tests server_physics_player_types_test
            server_physics_replay_test server_physics_formulas_test fuzzball-server"
  [server_games]="fuzzball_referee_tests"
)
# The CTest names each layer selects.
declare -A LAYER_TESTS=([core]=core_ [learning]=learning_ [worldmodel]=worldmodel_ [server]=server_
                        [server_games]="server_game_|server_log_Rcg")
LAYERS=${FUZZBALL_SANITIZED_LAYERS:-core learning worldmodel server}
TARGETS=() prefixes=()
for layer in $LAYERS; do
  [ -n "${LAYER_TARGETS[$layer]:-}" ] || { echo "test_sanitized: no layer '$layer' (core, learning, worldmodel, server, server_games)" >&2; exit 2; }
  read -r -a t <<<"$(echo ${LAYER_TARGETS[$layer]})"
  TARGETS+=("${t[@]}") prefixes+=("${LAYER_TESTS[$layer]}")
done
TESTS="^($(IFS='|'; echo "${prefixes[*]}"))"
# The server's whole games only when asked for.
EXCLUDE='^$'
[[ " $LAYERS " == *" server_games "* ]] || EXCLUDE="^(${LAYER_TESTS[server_games]})"
echo "test_sanitized: layers $LAYERS under address,undefined in $BUILD"

mkdir -p "$BUILD"
# -O1 (what the sanitizers' authors advise), line tables only (-g1: file:line in the
# reports at a fraction of the cost of -g), and no NDEBUG, so that asserts are checked too.
# Warnings are not errors here: GCC 12 gives false -Wmaybe-uninitialized inside libstdc++'s
# <regex> with the instrumentation (the main build, scripts/test.sh, has -Werror).
if ! cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
     "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" -DFUZZBALL_WERROR=OFF \
     -DFUZZBALL_SANITIZE=address,undefined >"$BUILD/configure.log" 2>&1; then
  cat "$BUILD/configure.log"
  echo "test_sanitized: cmake configure failed (log: $BUILD/configure.log)" >&2
  exit 1
fi
if ! cmake --build "$BUILD" -j"$(nproc)" --target "${TARGETS[@]}" >"$BUILD/build.log" 2>&1; then
  grep -E "error|Error" "$BUILD/build.log" | head -40 >&2 || true
  echo "test_sanitized: build failed (full log: $BUILD/build.log)" >&2
  exit 1
fi
# Any report fails the test: ASan aborts on its first error, UBSan is built not to recover.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
cd "$BUILD"
ctest --output-on-failure -j"$(nproc)" --timeout 900 -R "$TESTS" -E "$EXCLUDE" "$@"
