#!/usr/bin/env bash
# Plays a whole game (6000 cycles, synch mode) of two scripted teams on fuzzball-server and
# checks that the viewer's parser reads its .rcg like the raw text (viewer/test/parser.test.mjs,
# FUZZBALL_RCG_LOGS).   server_game_test.sh BIN_DIR
set -euo pipefail
bin=$(cd "${1:?usage: server_game_test.sh BIN_DIR}" && pwd)
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
work=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

port=$(python3 - <<'PY'
import socket
for base in range(26000, 30000, 3):
    try:
        socks = []
        for p in (base, base + 1, base + 2):
            s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM); socks.append(s); s.bind(('127.0.0.1', p))
        print(base); break
    except OSError:
        pass
    finally:
        for s in socks: s.close()
PY
)
(cd "$work" && exec "$bin/fuzzball-server" server::port="$port" server::coach_port=$((port + 1)) \
   server::olcoach_port=$((port + 2)) server::synch_mode=true server::auto_mode=true \
   server::game_log_dir="$work" server::text_logging=false --seed 7 >"$work/server.out" 2>&1) &
server=$!
pids+=("$server")
sleep 0.3
"$bin/fuzzball-scripted-team" -h 127.0.0.1 -p "$port" -t Left >"$work/left.out" 2>&1 &
pids+=("$!")
sleep 0.2
"$bin/fuzzball-scripted-team" -h 127.0.0.1 -p "$port" -t Right >"$work/right.out" 2>&1 &
pids+=("$!")
if ! wait "$server"; then
  tail -n 20 "$work"/*.out >&2
  echo "server_game_test: the server failed" >&2
  exit 1
fi
rcg=$(ls "$work"/*.rcg)
echo "server_game_test: $(grep -c '^(show ' "$rcg") show lines in $(basename "$rcg")"
cd "$root/viewer"
FUZZBALL_RCG_LOGS="$rcg" node --test --test-name-pattern='extra game logs' test/parser.test.mjs
