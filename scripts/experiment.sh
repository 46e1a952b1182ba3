#!/usr/bin/env bash
# A training campaign (thesis section 4.2): the series of a campaign file, each one
# scripts/train.sh series, then comparison plots and a report.
#
#   scripts/experiment.sh [--spec FILE.yaml] [--out DIR] [--var NAME=VALUE]...
#                         [--jobs N | --engine slurm [--partition P] [--time T]
#                                                    [--sbatch OPTION]... [--wait]]
#                         [--collect] [--runs N] [--games N] [--seed N] [--port N]
#                         [server::NAME=VALUE ...] [learning::KEY=VALUE ...]
#
#   --spec FILE  the campaign (default config/experiments/fig4_5.yaml); the shipped ones are
#                config/experiments/fig4_5.yaml, fig4_6.yaml, fig4_7_4_8.yaml, fig4_9.yaml.
#                Validated on load: an error names the file and the key.
#   --out DIR    default out/experiments/CAMPAIGN; each series in DIR/SERIES (train.sh's layout).
#   --var N=V    fills a {N} placeholder of the campaign (e.g. the strong team's start command).
#   --jobs N     runs played at once on this machine, over all series (GNU parallel).
#   --engine slurm  one sbatch --array job per series, one task per run (train.sh --engine
#                slurm); --wait waits for them, then writes the report.
#   --collect    rebuilds every series' CSVs and plots and the report from what is finished,
#                naming the runs still in progress.
#   --runs, --games, --seed, server:: and learning:: options override those of every series
#   (quick looks: --runs 2 --games 2 server::half_time=30).
# Re-running the same command continues after the last finished game of each run.
# Writes DIR/report.md (a table of means and 95% CIs per series) and the campaign's plots.
set -uo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
usage() { awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "$0"; }
die() { echo "experiment.sh: $*" >&2; exit 1; }

spec="$ROOT/config/experiments/fig4_5.yaml" out="" engine=local collect_only=0 wait_slurm=0
reader=() train=() slurm=()
while (($#)); do
  case "$1" in
    --spec) spec=${2:?--spec needs a file}; shift 2 ;;
    --out) out=${2:?--out needs a folder}; shift 2 ;;
    --var) reader+=(--var "${2:?--var needs NAME=VALUE}"); shift 2 ;;
    --runs|--games|--seed) reader+=("$1" "${2:?$1 needs a number}"); shift 2 ;;
    server::*|player::*|learning::*) reader+=(--option "$1"); shift ;;
    --jobs|--port|--kickoff-wait|--timeout|--retries) train+=("$1" "${2:?$1 needs a number}"); shift 2 ;;
    --engine) engine=${2:?--engine needs local or slurm}; shift 2 ;;
    --partition|--time|--sbatch) slurm+=("$1" "${2:?$1 needs a value}"); shift 2 ;;
    --wait) wait_slurm=1; shift ;;
    --collect) collect_only=1; shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "experiment.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
case "$engine" in local|slurm) ;; *) echo "experiment.sh: --engine must be local or slurm" >&2; exit 2 ;; esac

python=""
for py in python3 /usr/bin/python3; do
  "$py" -c 'import yaml' 2>/dev/null && { python=$py; break; }
done
[ -n "$python" ] || { "$ROOT/scripts/ensure_packages.sh" python3-yaml && python=/usr/bin/python3; } ||
  die "python3 with yaml is needed to read $spec (Debian python3-yaml)"
campaign_sh=$("$python" "$ROOT/scripts/campaign.py" "$spec" "${reader[@]}") || exit 2
eval "$campaign_sh"
[ -n "$out" ] || out="$ROOT/out/experiments/$campaign"
mkdir -p "$out" || die "cannot create $out"
out=$(cd "$out" && pwd)
if [ -z "${FUZZBALL_BIN_DIR:-}" ]; then
  "$ROOT/scripts/setup.sh" || exit 1
  export FUZZBALL_BIN_DIR="$ROOT/build/bin"
fi

series_cmd() { # I -> the train.sh command of series I in the array "cmd"
  local n=${series_names[$1]}
  local -n sa="series_args_$1"
  cmd=("$ROOT/scripts/train.sh" "${sa[@]}" --out "$out/$n" --name "$n" "${train[@]}")
}
n_series=${#series_names[@]}
played() { local f="$out/$1/games.csv"; [ -f "$f" ] && echo $(($(wc -l <"$f") - 1)) || echo 0; }

if ((!collect_only)); then
  total=0
  for ((i = 0; i < n_series; i++)); do
    series_cmd "$i"
    "${cmd[@]}" --prepare || exit $?
    local_runs=0 local_games=0
    declare -n sa="series_args_$i"
    for ((k = 0; k < ${#sa[@]}; k++)); do
      case "${sa[$k]}" in --runs) local_runs=${sa[$((k + 1))]} ;; --games) local_games=${sa[$((k + 1))]} ;; esac
    done
    unset -n sa
    total=$((total + local_runs * local_games))
  done
  # One campaign for the progress lines and the ETA of every series' games.
  export FUZZBALL_CAMPAIGN_DIR=$out FUZZBALL_CAMPAIGN_TOTAL=$total FUZZBALL_CAMPAIGN_START=$(date +%s)
  FUZZBALL_CAMPAIGN_DONE0=$(find "$out" -mindepth 4 -maxdepth 6 -type f -name games.csv -path '*/runs/r*/done/g*' | wc -l)
  FUZZBALL_PROGRESS_TTY=0; [ -t 2 ] && FUZZBALL_PROGRESS_TTY=1  # a bar after each game line
  export FUZZBALL_CAMPAIGN_DONE0 FUZZBALL_PROGRESS_TTY
  echo "experiment.sh: campaign $campaign: ${series_names[*]} ($total games, $FUZZBALL_CAMPAIGN_DONE0 done before) -> $out"

  if [ "$engine" = slurm ]; then
    pids=()
    for ((i = 0; i < n_series; i++)); do
      series_cmd "$i"
      if ((wait_slurm)); then "${cmd[@]}" --engine slurm "${slurm[@]}" --wait & pids+=("$!")
      else "${cmd[@]}" --engine slurm "${slurm[@]}" || exit 1; fi
    done
    status=0
    for pid in "${pids[@]}"; do wait "$pid" || status=1; done
    ((status == 0)) || die "a submission failed (see above)"
    ((wait_slurm)) || { echo "experiment.sh: submitted; when the tasks are done: the same command with --collect"; exit 0; }
  else
    command -v parallel >/dev/null || "$ROOT/scripts/ensure_packages.sh" parallel || die "GNU parallel is needed (Debian parallel)"
    jobs_file="$out/jobs.txt"
    for ((i = 0; i < n_series; i++)); do series_cmd "$i"; "${cmd[@]}" --print-jobs || exit 1; done >"$jobs_file"
    jobs=$(grep -c . "$jobs_file")
    njobs=$(awk '$1 == "--jobs" { print $2 }' RS=' ' <<<"${train[*]:-}")
    [ -n "$njobs" ] || njobs=$(( $(nproc) / ${FUZZBALL_CORES_PER_GAME:-1} )); ((njobs >= 1)) || njobs=1
    status=0
    if ((jobs)); then
      echo "experiment.sh: $jobs run(s) to play, $njobs at once"
      setpriv --pdeathsig TERM parallel --jobs "$njobs" --line-buffer --halt now,fail=1 :::: "$jobs_file" || status=1
    fi
  fi
fi

for ((i = 0; i < n_series; i++)); do series_cmd "$i"; "${cmd[@]}" --collect || status=1; done
((${status:-0} == 0)) || echo "experiment.sh: a run failed (see above); the report covers the finished games; re-run the same command to continue" >&2

for ((i = 0; i < ${#plot_files[@]}; i++)); do
  declare -n members="plot_series_$i"
  specs=()
  for m in "${members[@]}"; do (($(played "$m") > 0)) && specs+=("$m=$out/$m"); done
  unset -n members
  ((${#specs[@]})) && "$ROOT/scripts/plot_training.sh" --compare "$out/${plot_files[$i]}" "${specs[@]}"
done

# Means over all games of all runs (per-run means first, then mean and 95% CI over runs),
# and over the last game only.
stats() { # DIR -> "games all_mean all_ci last_mean last_ci gd_mean gd_ci"
  awk -F, '
    function tcrit(df) { split("12.706 4.303 3.182 2.776 2.571 2.447 2.365 2.306 2.262 2.228", t, " ")
                         return df < 1 ? 0 : df <= 10 ? t[df] : 1.96 + 2.5 / df }
    function ci(n, s, ss,   m, v) { if (n < 2) return 0; m = s / n; v = (ss - n * m * m) / (n - 1)
                                    return tcrit(n - 1) * sqrt(v > 0 ? v : 0) / sqrt(n) }
    NR > 1 { rows++; if ($2 > last) last = $2 }
    NR > 1 && $13 != "" { rs[$1] += $13; rn[$1]++; gd[$1] += $5; g[NR] = $2; v[NR] = $13 }
    END { for (i in g) if (g[i] == last) { ln++; ls += v[i]; lss += v[i] ^ 2 }
          for (r in rs) { m = rs[r] / rn[r]; n++; s += m; ss += m * m; d = gd[r] / rn[r]; ds += d; dss += d * d }
          if (!n) { printf "%d n/a n/a n/a n/a n/a n/a\n", rows; exit }
          printf "%d %.3f %.3f %s %s %.2f %.2f\n", rows, s / n, ci(n, s, ss),
                 ln ? sprintf("%.3f", ls / ln) : "n/a", ln ? sprintf("%.3f", ci(ln, ls, lss)) : "n/a",
                 ds / n, ci(n, ds, dss) }' "$1/games.csv"
}
{
  echo "# Campaign $campaign"
  echo
  echo "$description"
  echo
  echo "Campaign file: \`$spec\`${reader[*]:+, overrides: ${reader[*]}}. Reward per possession = mean"
  echo "reinforcement of the team's resolved possession decisions in a game."
  echo
  echo "| series | settings | games | reward/possession, all games | last game | goal difference per game |"
  echo "|---|---|---|---|---|---|"
  for ((i = 0; i < n_series; i++)); do
    n=${series_names[$i]}
    declare -n sa="series_args_$i"
    if (($(played "$n") > 0)); then read -r rows am ac lm lc gm gc <<<"$(stats "$out/$n")"
    else rows=0 am=n/a ac=n/a lm=n/a lc=n/a gm=n/a gc=n/a; fi
    echo "| $n | \`${sa[*]}\` | $rows | $am +- $ac | $lm +- $lc | $gm +- $gc |"
    unset -n sa
  done
  echo
  echo "(+- : 95% confidence half-width over runs, Student's t.)"
  for f in "${plot_files[@]}"; do [ -s "$out/$f" ] && { echo; echo "![$f]($f)"; }; done
} >"$out/report.md"
echo "experiment.sh: wrote $out/report.md"
exit "${status:-0}"
