#!/usr/bin/env bash
# --engine slurm for real, on a one-node cluster brought up on this machine
# (scripts/slurm_local.sh): a campaign of 2 series x 2 runs x 2 short games goes through
# sbatch --array; one task is killed (SIGKILL) in the middle of a game; the same command
# resubmits only the unfinished run, which continues after its last committed game. The
# results must hold every game once, nothing lost or doubled, and agree with the same
# campaign played locally with --jobs 2 and the same seeds (see COMPARED below). Fails (never
# skips) when Slurm cannot start.
#   slurm_campaign_test.sh SOURCE_DIR BIN_DIR
set -uo pipefail
src=${1:?source dir} bin=${2:?bin dir}
. "$src/tests/scripts/lib.sh"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/fuzzball-slurm-test-XXXXXX")
# 4 CPUs on 2 cores: the 4 runs play at once (a short game mostly waits for connections).
export FUZZBALL_SLURM_DIR="$tmp/cluster" FUZZBALL_SLURM_PORT=$((17000 + ($$ % 400) * 2)) FUZZBALL_SLURM_CPUS=4
export SLURM_CONF="$FUZZBALL_SLURM_DIR/slurm.conf" FUZZBALL_BIN_DIR="$bin" FUZZBALL_CORES_PER_GAME=1
trap '"$src/scripts/slurm_local.sh" stop >/dev/null 2>&1; rm -rf "$tmp"' EXIT
"$src/scripts/slurm_local.sh" start >"$tmp/cluster.log" 2>&1 || { cat "$tmp/cluster.log"; fail "the one-node Slurm cluster did not start"; }

args=(--spec "$src/config/experiments/fig4_5.yaml" --runs 2 --games 2 --seed 5 --kickoff-wait 30
      --timeout 300 server::half_time=10 server::kick_off_wait=10)
x="$src/scripts/experiment.sh"

"$x" "${args[@]}" --out "$tmp/slurm" --engine slurm >"$tmp/submit.log" 2>&1 || { cat "$tmp/submit.log"; fail "submission failed"; }
cat "$tmp/submit.log"; echo "[$SECONDS s] submitted"
# The kill comes once a game is committed, in the middle of a later one.
for _ in $(seq 1 1500); do ls "$tmp"/slurm/*/runs/r*/done/g1/games.csv >/dev/null 2>&1 && break; sleep 0.1; done
game=$(wait_mid_game "$tmp/slurm/*" 150 g2) || fail "no Slurm task got a game under way within 150 s"
series_dir=${game%/runs/*}; run=${game#*/runs/r}; run=${run%%/*}
job=$(tail -n 1 "$series_dir/slurm/jobs")
scancel --signal=KILL --full "${job}_${run}" || fail "scancel ${job}_${run} failed"
echo "[$SECONDS s] killed task ${job}_${run} while $game was playing"
for _ in $(seq 1 100); do [ -z "$(squeue -h -j "${job}_${run}" 2>/dev/null)" ] && break; sleep 0.2; done
expect_no_procs "$game" 15
all_jobs=$(cat "$tmp"/slurm/*/slurm/jobs | paste -sd, -)
for _ in $(seq 1 600); do [ -z "$(squeue -h -j "$all_jobs" 2>/dev/null)" ] && break; sleep 0.5; done
[ -z "$(squeue -h -j "$all_jobs" 2>/dev/null)" ] || fail "the Slurm tasks did not finish within 300 s"
echo "[$SECONDS s] tasks done"; "$x" "${args[@]}" --out "$tmp/slurm" --collect >"$tmp/collect.log" 2>&1
cat "$tmp/collect.log"
grep -q "run $run: [01]/2 games" "$tmp/collect.log" || fail "--collect does not name the cut-off run $run"
before=$(cat "$tmp"/slurm/*/runs/r*/done/g*/games.csv | sort)

"$x" "${args[@]}" --out "$tmp/slurm" --engine slurm --wait >"$tmp/resume.log" 2>&1 || { cat "$tmp/resume.log"; fail "the resumed campaign failed"; }
cat "$tmp/resume.log"; echo "[$SECONDS s] resumed"
grep -q "submitted Slurm job .*: runs $run," "$tmp/resume.log" || fail "the resume did not resubmit exactly run $run"
for s in q phc; do check_series "$tmp/slurm/$s" 2 2; done
while read -r row; do
  grep -qxF "$row" <(cat "$tmp"/slurm/{q,phc}/games.csv) || fail "row lost or changed by the resume: $row"
done <<<"$before"
cat "$tmp"/slurm/*/slurm/*_*.out | grep -c 'Fuzzball .* - ' >/dev/null

FUZZBALL_CORES_PER_GAME=1 "$x" "${args[@]}" --out "$tmp/local" --jobs 2 >"$tmp/local.log" 2>&1 || { cat "$tmp/local.log"; fail "the local campaign failed"; }
echo "[$SECONDS s] local done"; grep "game [12]/2" "$tmp/local.log"
for s in q phc; do check_series "$tmp/local/$s" 2 2; done

# COMPARED: fuzzball-server applies a command when its datagram arrives and draws its noise
# from the one game RNG then; the order in which 22 players' datagrams arrive within a cycle
# differs between two plays, and so does the number of see messages (each drawing noise)
# sent before kick-off, which depends on when the players connect. So two plays of a seed
# are not the same game, and scores and rewards are not compared. Compared: the same games
# (series, run, game), each played once, with the same seed and the same opponent.
for s in q phc; do
  for d in "$tmp/slurm/$s" "$tmp/local/$s"; do
    for g in "$d"/runs/r*/games/g*; do
      r=${g#*/runs/r}; r=${r%%/*}
      echo "$r ${g##*/g} $(grep -a -m 1 '^(team ' "$g"/*.rcg | awk '{ print $3, $4 }') $(cat "$g/seed" 2>/dev/null)"
    done | sort >"$d.keys"
  done
  diff "$tmp/slurm/$s.keys" "$tmp/local/$s.keys" || fail "series $s: the Slurm and the local campaign played different games"
done
echo "PASS: 2 series x 2 runs x 2 games through sbatch --array; task ${job}_${run} killed mid-game and resumed, nothing lost or doubled; same games as --jobs 2"
