#!/usr/bin/env bash
# The thesis's RoboCup comparisons (section 4.2) with scripts/train.sh, and a short report:
#   Q-learning vs PHC against the baseline ("Dummy") team (figure 4.5), and
#   PHC with and without weighted strategy sharing (figure 4.9),
# each RUNS runs x GAMES games (the thesis: 5 x 10), vectors reset at the start of each run.
#
#   scripts/experiment.sh [--runs 5] [--games 10] [--out out/experiment] [--seed 1]
#                         [--port 6000] [server::NAME=VALUE ...]
#
# Writes OUT/{q,phc,phc-wss}/ (train.sh output each), OUT/q_vs_phc.png, OUT/wss.png and
# OUT/report.md (the plots and a table of means and 95% CIs). A documented command, not a
# test: 3 x 5 x 10 full games take hours (use server::half_time=NN for shorter games).
set -uo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
usage() { sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; }

runs=5 games=10 out="$ROOT/out/experiment" seed=1 port=6000
pass=()
while (($#)); do
  case "$1" in
    --runs) runs=${2:?}; shift 2 ;;
    --games) games=${2:?}; shift 2 ;;
    --out) out=${2:?}; shift 2 ;;
    --seed) seed=${2:?}; shift 2 ;;
    --port) port=${2:?}; shift 2 ;;
    server::*|player::*) pass+=("$1"); shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "experiment.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
mkdir -p "$out" && out=$(cd "$out" && pwd)

series() { # NAME ALGORITHM WSS
  echo "== $1: $2, WSS $3, $runs x $games games against the baseline"
  "$ROOT/scripts/train.sh" --runs "$runs" --games "$games" --opponent baseline --algorithm "$2" \
    --wss "$3" --out "$out/$1" --seed "$seed" --port "$port" "${pass[@]}"
}
series q q off || exit $?
series phc phc off || exit $?
series phc-wss phc on || exit $?

"$ROOT/scripts/plot_training.sh" --compare "$out/q_vs_phc.png" "Q-learning=$out/q" "PHC=$out/phc"
"$ROOT/scripts/plot_training.sh" --compare "$out/wss.png" "PHC without WSS=$out/phc" "PHC with WSS=$out/phc-wss"

# Means over all games of all runs (per-run means first, then mean and 95% CI over runs),
# and over the last game only.
stats() { # DIR -> "all_mean all_ci last_mean last_ci gd_mean gd_ci"
  awk -F, -v last="$games" '
    function tcrit(df) { split("12.706 4.303 3.182 2.776 2.571 2.447 2.365 2.306 2.262 2.228", t, " ")
                         return df < 1 ? 0 : df <= 10 ? t[df] : 1.96 + 2.5 / df }
    function ci(n, s, ss,   m, v) { if (n < 2) return 0; m = s / n; v = (ss - n * m * m) / (n - 1)
                                    return tcrit(n - 1) * sqrt(v > 0 ? v : 0) / sqrt(n) }
    NR > 1 && $13 != "" { rs[$1] += $13; rn[$1]++; gd[$1] += $5
                          if ($2 == last) { ln++; ls += $13; lss += $13 ^ 2 } }
    END { for (r in rs) { m = rs[r] / rn[r]; n++; s += m; ss += m * m; d = gd[r] / rn[r]; ds += d; dss += d * d }
          if (!n) { print "n/a n/a n/a n/a n/a n/a"; exit }
          printf "%.3f %.3f %s %s %.2f %.2f\n", s / n, ci(n, s, ss),
                 ln ? sprintf("%.3f", ls / ln) : "n/a", ln ? sprintf("%.3f", ci(ln, ls, lss)) : "n/a",
                 ds / n, ci(n, ds, dss) }' "$1/games.csv"
}
{
  echo "# Learning in matches: experiment report"
  echo
  echo "$runs runs x $games games per series against the baseline (if-else) team, seed $seed,"
  echo "server options: ${pass[*]:-(defaults)}. Reward per possession = mean reinforcement of the"
  echo "team's resolved possession decisions in a game (thesis figures 4.5, 4.9)."
  echo
  echo "| series | reward/possession, all games | last game | goal difference per game |"
  echo "|---|---|---|---|"
  for s in q phc phc-wss; do
    read -r am ac lm lc gm gc <<<"$(stats "$out/$s")"
    echo "| $s | $am +- $ac | $lm +- $lc | $gm +- $gc |"
  done
  echo
  echo "(+- : 95% confidence half-width over runs, Student's t.)"
  echo
  echo "![Q vs PHC](q_vs_phc.png)"
  echo
  echo "![PHC with and without WSS](wss.png)"
} >"$out/report.md"
echo "experiment.sh: wrote $out/report.md"
