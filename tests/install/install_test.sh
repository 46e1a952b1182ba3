#!/usr/bin/env bash
# Installs the build into a temporary prefix, moves the tree elsewhere (so nothing can lean
# on the paths it was installed to, nor on the source or build tree) and uses it the way a
# user would: from an unrelated folder, with a clean environment and only the moved bin/ on
# PATH. It checks the layout, that no installed text file names the source, build or first
# install folders, the configuration search order (--config, then the user's
# XDG_CONFIG_HOME/fuzzball, then the shipped copy) and plays a short game to the end.
#   install_test.sh SOURCE_DIR BUILD_DIR
set -uo pipefail
src=$(cd "${1:?source folder}" && pwd)
build=$(cd "${2:?build folder}" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
expect() { # DESCRIPTION TEXT PATTERN: grep -E PATTERN in TEXT
  grep -Eq -- "$3" <<<"$2" || { fail "$1: expected /$3/ in:"; sed 's/^/    /' <<<"$2" >&2; }
}

stage=$tmp/stage
cmake --install "$build" --prefix "$stage" >"$tmp/install.log" 2>&1 ||
  { cat "$tmp/install.log" >&2; echo "FAIL: cmake --install" >&2; exit 1; }
mkdir -p "$tmp/elsewhere"
mv "$stage" "$tmp/elsewhere/fuzzball"
prefix=$tmp/elsewhere/fuzzball
share=$prefix/share/fuzzball

# Layout.
for f in bin/fuzzball bin/fuzzball-server bin/fuzzball-player bin/fuzzball-goalie \
         bin/fuzzball-scripted-team bin/fuzzball-wss bin/fuzzball-tileworld \
         bin/fuzzball-rcg-stats share/fuzzball/scripts/match.sh share/fuzzball/scripts/start.sh \
         share/fuzzball/scripts/train.sh share/fuzzball/scripts/experiment.sh \
         share/fuzzball/scripts/campaign.py share/fuzzball/scripts/strength.sh \
         share/fuzzball/scripts/view.sh share/fuzzball/scripts/compare_strength.py \
         share/fuzzball/build/bin/fuzzball-server; do
  [ -x "$prefix/$f" ] || fail "$f is not installed as an executable"
done
for f in config/team.yaml config/formation.yaml config/learning.yaml viewer/index.html \
         viewer/serve.mjs LICENSE README.md docs/install.md; do
  [ -f "$share/$f" ] || fail "share/fuzzball/$f is not installed"
done
[ ! -e "$share/viewer/node_modules" ] || fail "viewer/node_modules is installed"
[ ! -e "$share/viewer/test" ] || fail "the viewer's tests are installed"

# Nothing installed may point back at the source tree, the build tree or the first prefix.
refs=$(grep -rIl -e "$src" -e "$build" -e "$stage" "$prefix" 2>/dev/null)
[ -z "$refs" ] || fail "installed files name the source, build or install folder: $refs"
for b in "$prefix"/bin/fuzzball-*; do
  readelf -d "$b" 2>/dev/null | grep -E "RPATH|RUNPATH" | grep -q -e "$src" -e "$build" &&
    fail "$(basename "$b") has a run path into the build tree"
done

# A user's session: clean environment, an unrelated working folder.
mkdir -p "$tmp/home" "$tmp/work"
cd "$tmp/work"
run() { env -i PATH="$prefix/bin:/usr/bin:/bin" HOME="$tmp/home" "$@" 2>&1; }
free_port() { # a base port whose three UDP ports are free
  local p hex busy
  for _ in $(seq 1 50); do
    p=$((20000 + RANDOM % 30000)) busy=0
    for q in "$p" $((p + 1)) $((p + 2)); do
      hex=$(printf '%04X' "$q")
      grep -qi ":$hex " /proc/net/udp /proc/net/udp6 2>/dev/null && busy=1
    done
    ((busy)) || { echo "$p"; return; }
  done
  echo 0
}

out=$(run fuzzball --help) || fail "fuzzball --help exited with $?"
expect "fuzzball --help" "$out" "fuzzball match"
out=$(run fuzzball server --help) || fail "fuzzball server --help exited with $?"
expect "fuzzball server --help" "$out" "server::"
out=$(run fuzzball config)
[ "$out" = "$share/config/team.yaml" ] || fail "default config is '$out', not the shipped one"

# A short whole game (two 100-cycle halves, no extra time) with the shipped configuration.
port=$(free_port)
out=$(run fuzzball match --port "$port" --timeout 240 server::half_time=10 \
        server::nr_extra_halfs=0 server::penalty_shoot_outs=false); status=$?
((status == 0)) || fail "fuzzball match exited with $status"
expect "fuzzball match" "$out" "^Final score \(cycle 200\): Fuzzball [0-9]+ - [0-9]+ Baseline$"
rcg=$(sed -n 's/^Game log: //p' <<<"$out")
case "$rcg" in
  "$tmp/home/.local/share/fuzzball/matches/"*.rcg) [ -s "$rcg" ] || fail "game log $rcg is empty" ;;
  *) fail "game log '$rcg' is not in the user's data folder" ;;
esac
[ -z "$rcg" ] || grep -aq "time_over" "$rcg" || fail "the game log does not reach time_over"

# The user's configuration wins over the shipped one, --config over both: a broken user
# team.yaml must stop the players, and --config must get past it.
out=$(run fuzzball config --init)
expect "fuzzball config --init" "$out" "^$tmp/home/.config/fuzzball/team.yaml$"
echo "no_such_key: 1" >>"$tmp/home/.config/fuzzball/team.yaml"
port=$(free_port)
out=$(run fuzzball start -p "$port" -n 1)
expect "start with the user's broken team.yaml" "$out" "home/.config/fuzzball/team.yaml: no_such_key"
out=$(run fuzzball start -p "$port" -n 1 --config "$share/config/team.yaml")
grep -q "no_such_key" <<<"$out" && fail "--config did not win over the user's team.yaml"
expect "start with --config" "$out" "no server answered"
out=$(run fuzzball match --port "$port" --timeout 60 server::half_time=10); status=$?
((status != 0)) || fail "fuzzball match played with the user's broken team.yaml"

((failures == 0)) && echo "install test: all checks passed"
exit $((failures > 0))
