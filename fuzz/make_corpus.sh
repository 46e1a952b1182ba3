#!/usr/bin/env bash
# Builds the libFuzzer seed corpora from the recorded rcssserver traffic:
#   OUT/messages/  every distinct message the server sent (RECV lines of the client logs)
#   OUT/sexp/      the same plus every distinct command the clients sent (SEND lines)
#   OUT/rcg/       a sample of game-log lines (show / playmode / team / msg)
#   OUT/config/    team.yaml seeds for team_config_fuzz (from config/, not the traces)
#   OUT/vectors/   a saved-vector file for vector_file_fuzz
#   OUT/messages.dict  a libFuzzer dictionary of protocol words
# Usage: fuzz/make_corpus.sh [SHARED_DIR] [OUT_DIR]
#   SHARED_DIR defaults to $FUZZBALL_SHARED_DIR or <repo>/../shared, OUT_DIR to build-fuzz/corpus.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
shared="${1:-${FUZZBALL_SHARED_DIR:-$repo/../shared}}"
out="${2:-$repo/build-fuzz/corpus}"
traces="$shared/rcss-traces"
if [[ ! -d "$traces" ]]; then
  echo "make_corpus.sh: $traces not found" >&2
  exit 1
fi
mkdir -p "$out/messages" "$out/sexp" "$out/rcg"

# One file per distinct line (input sorted and unique, so re-running writes the same files).
write_lines() {  # $1 = directory, $2 = name prefix; lines on stdin
  awk -v dir="$1" -v prefix="$2" '{ f = sprintf("%s/%s%06d", dir, prefix, NR); printf "%s", $0 > f; close(f) }'
}

cat "$traces"/*/*.log | awk -F'\t' '$2 == "RECV" { print $3 }' | sort -u | write_lines "$out/messages" msg
cat "$traces"/*/*.log | awk -F'\t' '{ print $3 }' | sort -u | write_lines "$out/sexp" sexp
for rcg in "$traces"/*/game.rcg; do
  grep -E '^\((playmode|team|msg) ' "$rcg" || true
  grep -E '^\(show ' "$rcg" | awk 'NR % 50 == 1' || true
done | sort -u | write_lines "$out/rcg" rcg

cat > "$out/messages.dict" <<'DICT'
"(see "
"(sense_body "
"(hear "
"(fullstate "
"(see_global "
"(ok "
"(ok look "
"(ok team_names "
"(error "
"(warning "
"(init "
"(reconnect "
"(change_player_type "
"(score "
"(think)"
"(server_param "
"(player_param "
"(player_type "
"(show "
"(playmode "
"(team "
"(msg "
"((f "
"((g "
"((b)"
"((p "
"((l "
"(F)"
"(G)"
"(B)"
"(P)"
"\"TeamL\""
" goalie"
" referee "
" self "
" our "
" opp "
" online_coach_left "
" coach "
"(pmode "
"(vmode "
"(count "
"(arm "
"(focus_point "
"(stamina "
"(collision "
"(foul "
" -0"
" 1e-16"
" nan"
" 0x9"
DICT
# Seeds of team_config_fuzz: the shipped team.yaml and a few edits of it.
mkdir -p "$out/config"
cp "$repo/config/team.yaml" "$out/config/team.yaml"
sed 's/^decision: .*/decision: learned/' "$repo/config/team.yaml" >"$out/config/learned.yaml"
grep -v '^ *#' "$repo/config/team.yaml" | grep -v '^$' >"$out/config/bare.yaml"
printf 'client: {server_wait_seconds: 2, see_wait_ms: 10}\nroles: {tie_margin_cycles: 0.5}\n' \
  >"$out/config/flow.yaml"
# Its dictionary: every key of team.yaml and a few YAML tokens.
{ grep -o '^ *[a-z_]*:' "$repo/config/team.yaml" | tr -d ' ' | sort -u | sed 's/.*/"&"/'
  printf '%s\n' '"- "' '"{"' '"}"' '"["' '"]"' '"? "' '"&a "' '"*a"' '"!!str "' '"~"' '".inf"' \
    '"1e999"' '"0x10"' '"\x0a  "' '"learned"' '"baseline"'; } >"$out/config.dict"

# Seed of vector_file_fuzz: a version-2 file with a PHC and a Q activity, as the learning
# library writes them.
mkdir -p "$out/vectors"
cat >"$out/vectors/v2.yaml" <<'VEC'
# Learned fuzzy-state-aggregation vectors of one agent; see docs/learning.md, section Vector files.
format: fuzzball-vectors/2
team: Fuzzball
unum: 2
games: 5
activities:
  dribble:
    algorithm: phc
    labels: 2
    variables: 2
    total_reward: 17.96966144962046
    updates: 153
    q: [-1.8291023833472506, 3.5711364000217, 4.469492582624232, -4.41883932540028]
    pi: [0.25, 0.5, 0.125, 0.125]
  shoot:
    algorithm: q
    labels: 2
    variables: 2
    total_reward: 0
    updates: 0
    q: [2.2222222222222223, 2.2222222222222223, 2.2222222222222223, 2.2222222222222223]
activity_count: 2
VEC
echo "corpus: $(ls "$out/config" | wc -l) configs, $(ls "$out/vectors" | wc -l) vector files, $(ls "$out/messages" | wc -l) messages, $(ls "$out/sexp" | wc -l) sexp seeds," \
     "$(ls "$out/rcg" | wc -l) rcg lines in $out"
