#!/usr/bin/env bash
# Campaign files and train.sh arguments are validated: every shipped campaign loads, and bad
# input stops with an error that names the file and the key (no game is played).
#   campaign_spec_test.sh SOURCE_DIR BIN_DIR
set -uo pipefail
src=${1:?source dir} bin=${2:?bin dir}
. "$src/tests/scripts/lib.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/fuzzball-spec-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
python3 -c 'import yaml' 2>/dev/null || /usr/bin/python3 -c 'import yaml' 2>/dev/null ||
  "$src/scripts/ensure_packages.sh" python3-yaml || fail "python3-yaml cannot be installed"
reader=("$src/scripts/campaign.py")
python3 -c 'import yaml' 2>/dev/null && reader=(python3 "${reader[@]}") || reader=(/usr/bin/python3 "${reader[@]}")

for f in "$src"/config/experiments/*.yaml; do
  vars=(); [[ $f == */fig4_6.yaml ]] && vars=(--var strong_team='/opt/strong/start.sh -t Strong')
  "${reader[@]}" "$f" "${vars[@]}" >"$tmp/ok.sh" 2>"$tmp/err" || { cat "$tmp/err"; fail "$f does not load"; }
  grep -q '^series_args_0=(--runs ' "$tmp/ok.sh" || fail "$f: no series read"
done
"${reader[@]}" "$src/config/experiments/fig4_6.yaml" >/dev/null 2>"$tmp/err" && fail "fig4_6 loaded without its strong team"
grep -q 'series.phc-strong.opponents\[0\].*--var strong_team' "$tmp/err" || fail "fig4_6 without --var: $(cat "$tmp/err")"
"${reader[@]}" "$src/config/experiments/fig4_7_4_8.yaml" >"$tmp/ok.sh" || fail "fig4_7_4_8 does not load"
grep -q "opponents baseline,baseline,self" "$tmp/ok.sh" || fail "fig4_7_4_8 schedule: $(cat "$tmp/ok.sh")"

# expect_error YAML KEY_PATTERN: the reader must exit 2 naming the file and the key.
expect_error() {
  printf '%s\n' "$1" >"$tmp/c.yaml"
  "${reader[@]}" "$tmp/c.yaml" >/dev/null 2>"$tmp/err"
  local rc=$?
  ((rc == 2)) || fail "exit $rc (expected 2) for: $1"
  grep -q "$tmp/c.yaml: $2" "$tmp/err" || fail "error '$(cat "$tmp/err")' does not name '$2' for: $1"
}
base='defaults: {runs: 1, games: 2, seed: 1, algorithm: phc, wss: off, opponents: [baseline], server: fuzzball-server}'
expect_error "$base"$'\n''series: {a: {wss: maybe}}' 'series.a.wss: must be on or off'
expect_error "$base"$'\n''series: {a: {algorithm: sarsa}}' 'series.a.algorithm'
expect_error "$base"$'\n''series: {a: {runs: 0}}' 'series.a.runs'
expect_error "$base"$'\n''series: {a: {gmaes: 3}}' 'series.a.gmaes: unknown key'
expect_error "$base"$'\n''series: {a: {opponents: []}}' 'series.a.opponents'
expect_error "$base"$'\n''series: {a: {opponents: [baseline, self, self]}}' 'series.a.opponents: names 3 games'
expect_error "$base"$'\n''series: {a: {opponents: ["{team}"]}}' 'series.a.opponents\[0\]: uses {team}'
expect_error "$base"$'\n''series: {a: {server: ./no-such-server}}' 'series.a.server: .*not found'
expect_error "$base"$'\n''series: {a: {server_options: {half_time: [1, 2]}}}' 'series.a.server_options.half_time'
expect_error 'defaults: {runs: 1}'$'\n''series: {a: {}}' 'series.a.algorithm: missing'
expect_error "$base"$'\n''series: {}' 'series: missing or empty'
expect_error "$base"$'\n''series: {a: {}}'$'\n''plots: [{file: x.png, series: [b]}]' 'plots\[0\].series'
expect_error "$base"$'\n''serie: {a: {}}' 'serie: unknown key'
expect_error 'series: [a' 'not valid YAML'
expect_error "$base"$'\n''series: {a: {learning: {"Learner.Gamma": 1}}}' 'series.a.learning.Learner.Gamma: not a dotted key'
expect_error "$base"$'\n''series: {a: {learning: {learner: {gamma: 1}}}}' 'series.a.learning.learner: must be a value'
# learning: a series' values over the defaults', passed to train.sh as learning::KEY=VALUE.
printf '%s\n' "${base%\}}, learning: {learner.gamma: 0.5, shoot.max_distance_m: 30}}" \
  'series: {a: {learning: {shoot.max_distance_m: 22, pass.opponents: [0, 3]}}, b: {}}' >"$tmp/c.yaml"
"${reader[@]}" "$tmp/c.yaml" >"$tmp/ok.sh" || fail "a campaign with learning: does not load"
grep -q "^series_args_0=(.* learning::learner.gamma=0.5 learning::shoot.max_distance_m=22 'learning::pass.opponents=\[0, 3\]')" "$tmp/ok.sh" ||
  fail "series a's learning options: $(cat "$tmp/ok.sh")"
grep -q "^series_args_1=(.* learning::learner.gamma=0.5 learning::shoot.max_distance_m=30)" "$tmp/ok.sh" ||
  fail "series b's learning options (the defaults'): $(cat "$tmp/ok.sh")"
# experiment.sh passes the reader's error on and exits 2 without playing.
printf '%s\n' "$base" 'series: {a: {wss: maybe}}' >"$tmp/c.yaml"
FUZZBALL_BIN_DIR="$bin" "$src/scripts/experiment.sh" --spec "$tmp/c.yaml" --out "$tmp/x" >/dev/null 2>"$tmp/err"
(($? == 2)) && grep -q 'series.a.wss' "$tmp/err" || fail "experiment.sh with a bad campaign: $(cat "$tmp/err")"

# train.sh: bad arguments, and a folder started with other settings is not continued.
t=(env FUZZBALL_BIN_DIR="$bin" "$src/scripts/train.sh")
"${t[@]}" --opponents "baseline,'oops" --out "$tmp/t" 2>"$tmp/err"; (($? == 2)) || fail "unbalanced --opponents accepted"
grep -q 'unbalanced single quote' "$tmp/err" || fail "--opponents error: $(cat "$tmp/err")"
"${t[@]}" --games 2 --out "$tmp/t" --prepare || fail "train.sh --prepare failed"
"${t[@]}" --games 3 --out "$tmp/t" --prepare 2>"$tmp/err" && fail "a folder was continued with other settings"
grep -q "$tmp/t/settings: .*(games: was '2', now '3')" "$tmp/err" || fail "settings error: $(cat "$tmp/err")"

# train.sh learning::KEY=VALUE: the series' learning.yaml gets the value, its comments stay;
# an unknown key or a value of another kind stops with the key named; so does a key that
# train.sh sets itself; the options are part of the settings.
"${t[@]}" --out "$tmp/l" --prepare learning::learner.gamma=0.5 'learning::pass.opponents=[0, 3]' ||
  fail "train.sh --prepare with learning:: options failed"
diff "$src/config/learning.yaml" "$tmp/l/config/learning.yaml" >"$tmp/diff"
[ "$(grep -c '^>' "$tmp/diff")" = 2 ] && grep -q '^>   gamma: 0.5$' "$tmp/diff" &&
  grep -q '^>   opponents: \[0, 3\]$' "$tmp/diff" || fail "learning.yaml of the series: $(cat "$tmp/diff")"
grep -qx 'learning=learner.gamma=0.5' "$tmp/l/settings" || fail "settings: $(cat "$tmp/l/settings")"
"${t[@]}" --out "$tmp/l2" --prepare learning::learner.gama=0.5 2>"$tmp/err"; (($? == 2)) || fail "an unknown learning key was accepted"
grep -q 'learner.gama: no such key' "$tmp/err" || fail "unknown learning key: $(cat "$tmp/err")"
"${t[@]}" --out "$tmp/l3" --prepare learning::learner.gamma=high 2>"$tmp/err"; (($? == 2)) || fail "gamma=high was accepted"
grep -q 'learner.gamma=high: must be a number' "$tmp/err" || fail "gamma=high: $(cat "$tmp/err")"
"${t[@]}" --out "$tmp/l4" --prepare learning::learner=1 2>"$tmp/err"; (($? == 2)) || fail "a section was replaced"
grep -q 'learner: is a section' "$tmp/err" || fail "learner=1: $(cat "$tmp/err")"
"${t[@]}" --out "$tmp/l5" --prepare learning::algorithm=q 2>"$tmp/err"; (($? == 2)) || fail "learning::algorithm accepted"
grep -q 'use --algorithm' "$tmp/err" || fail "learning::algorithm: $(cat "$tmp/err")"
"${t[@]}" --out "$tmp/l" --prepare learning::learner.gamma=0.6 2>"$tmp/err" && fail "continued with another learning option"
grep -q "(learning: was 'learner.gamma=0.5', now 'learner.gamma=0.6')" "$tmp/err" || fail "settings error: $(cat "$tmp/err")"
echo "PASS: shipped campaigns load; bad campaigns and arguments name the file and key"
