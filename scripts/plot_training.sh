#!/usr/bin/env bash
# Learning curves of scripts/train.sh output (thesis figures 4.5, 4.6, 4.9).
#
#   scripts/plot_training.sh OUT
#       reads OUT/games.csv; writes OUT/curve.csv (game,runs,mean_reward,ci95,
#       mean_goal_diff,goal_diff_ci95), OUT/reward.png (mean reward per possession over
#       games, mean over runs with its 95% band) and OUT/goal_diff.png; from OUT/decisions.csv
#       (scripts/reward_over_time.py) OUT/reward_time.csv, OUT/reward_time.png (reward over
#       the time of a run, smoothed as the thesis draws it) and OUT/reward_in_game.png.
#   scripts/plot_training.sh --compare PNG LABEL=OUT [LABEL=OUT ...]
#       one figure with every series' reward curve and band (e.g. Q vs PHC, WSS on / off).
#
# The band is the 95% confidence interval of the mean over runs (Student's t with runs - 1
# degrees of freedom; none with one run). Needs gnuplot (gnuplot-nox); without it the CSVs
# are still written and the script says so.
set -uo pipefail

usage() { sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; }

# games.csv -> curve.csv
curve() {
  awk -F, '
    function tcrit(df) {
      split("12.706 4.303 3.182 2.776 2.571 2.447 2.365 2.306 2.262 2.228", t, " ")
      if (df < 1) return 0
      if (df <= 10) return t[df]
      return 1.96 + 2.5 / df
    }
    NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    {
      g = $col["game"] + 0
      if (g > maxg) maxg = g
      if ($col["mean_reward"] != "") { n[g]++; s[g] += $col["mean_reward"]; ss[g] += $col["mean_reward"] ^ 2 }
      m[g]++; d[g] += $col["goal_diff"]; dd[g] += $col["goal_diff"] ^ 2
    }
    END {
      print "game,runs,mean_reward,ci95,mean_goal_diff,goal_diff_ci95"
      for (g = 1; g <= maxg; g++) {
        if (!m[g]) continue
        mr = ""; ci = ""
        if (n[g]) {
          mr = s[g] / n[g]
          v = n[g] > 1 ? (ss[g] - n[g] * mr * mr) / (n[g] - 1) : 0
          ci = n[g] > 1 ? tcrit(n[g] - 1) * sqrt(v > 0 ? v : 0) / sqrt(n[g]) : 0
          mr = sprintf("%.4f", mr); ci = sprintf("%.4f", ci)
        }
        md = d[g] / m[g]
        vd = m[g] > 1 ? (dd[g] - m[g] * md * md) / (m[g] - 1) : 0
        cd = m[g] > 1 ? tcrit(m[g] - 1) * sqrt(vd > 0 ? vd : 0) / sqrt(m[g]) : 0
        printf "%d,%d,%s,%s,%.4f,%.4f\n", g, m[g], mr, ci, md, cd
      }
    }' "$1"
}

terminal() {
  for t in pngcairo png; do
    gnuplot -e "set terminal $t" >/dev/null 2>&1 && { echo "$t"; return; }
  done
}

need_gnuplot() {
  if ! command -v gnuplot >/dev/null 2>&1; then
    echo "plot_training.sh: gnuplot not found (apt-get install gnuplot-nox); CSVs written, no PNG" >&2
    exit 0
  fi
}

if [ "${1:-}" = "--compare" ]; then
  png=${2:?--compare needs PNG and LABEL=OUT arguments}
  shift 2
  (($#)) || { usage; exit 2; }
  plots=()
  i=0
  for spec in "$@"; do
    i=$((i + 1))
    label=${spec%%=*} dir=${spec#*=}
    [ -f "$dir/games.csv" ] || { echo "plot_training.sh: $dir/games.csv not found" >&2; exit 1; }
    curve "$dir/games.csv" >"$dir/curve.csv"
    plots+=("'$dir/curve.csv' every ::1 using 1:(\$3-\$4):(\$3+\$4) with filledcurves lc $i fs transparent solid 0.2 noborder notitle"
            "'$dir/curve.csv' every ::1 using 1:3 with linespoints lc $i lw 2 title '$label'")
  done
  need_gnuplot
  t=$(terminal)
  joined=$(IFS=,; echo "${plots[*]}")
  gnuplot 2> >(grep -v "^Warning: empty . range" >&2) <<EOF || { echo "plot_training.sh: gnuplot failed" >&2; exit 1; }
set terminal $t size 800,500
set output '$png'
set datafile separator ','
set title 'Mean reward per possession (mean over runs, 95% band)'
set xlabel 'game'
set xtics 1
set ylabel 'reward per possession'
set key outside bottom center horizontal
set grid
plot $joined
EOF
  exit 0
fi

out=${1:-}
[ -n "$out" ] && [ "$out" != -h ] && [ "$out" != --help ] || { usage; exit 2; }
[ -f "$out/games.csv" ] || { echo "plot_training.sh: $out/games.csv not found" >&2; exit 1; }
curve "$out/games.csv" >"$out/curve.csv"
time_curve=0
if [ -f "$out/decisions.csv" ]; then
  python3 "$(dirname "${BASH_SOURCE[0]}")/reward_over_time.py" "$out" && time_curve=1
fi
need_gnuplot
t=$(terminal)
gnuplot 2> >(grep -v "^Warning: empty . range" >&2) <<EOF || { echo "plot_training.sh: gnuplot failed" >&2; exit 1; }
set terminal $t size 800,500
set datafile separator ','
set grid
set xlabel 'game'
set xtics 1
set key bottom right
set output '$out/reward.png'
set title 'Mean reward per possession (mean over runs, 95% band)'
set ylabel 'reward per possession'
plot '$out/curve.csv' every ::1 using 1:(\$3-\$4):(\$3+\$4) with filledcurves fs transparent solid 0.25 noborder title '95% band', \
     '' every ::1 using 1:3 with linespoints lw 2 title 'mean'
set output '$out/goal_diff.png'
set title 'Goal difference per game (mean over runs, 95% band)'
set ylabel 'goals for - goals against'
plot '$out/curve.csv' every ::1 using 1:(\$5-\$6):(\$5+\$6) with filledcurves fs transparent solid 0.25 noborder title '95% band', \
     '' every ::1 using 1:5 with linespoints lw 2 title 'mean'
EOF
((time_curve)) || exit 0
games_n=$(awk -F, 'NR > 1 && $1 > m { m = $1 } END { print m + 0 }' "$out/reward_time.csv")
gnuplot 2> >(grep -v "^Warning: empty . range" >&2) <<EOF || { echo "plot_training.sh: gnuplot failed" >&2; exit 1; }
set terminal $t size 900,500
set datafile separator ','
set grid
set key bottom right
set output '$out/reward_time.png'
set title 'Reward per possession over the games of a run (mean over runs; line: bi-Laplace, 7 iterations)'
set xlabel 'time (games since the start of the run)'
set ylabel 'reward per possession'
plot '$out/reward_time.csv' every ::1 using 3:(\$5-\$6):(\$5+\$6) with filledcurves fs transparent solid 0.15 noborder title '95% band', \
     '' every ::1 using 3:5 with points pt 7 ps 0.5 title 'per minute', \
     '' every ::1 using 3:7 with lines lw 2 title 'smoothed'
set output '$out/reward_in_game.png'
set title 'Reward per possession within each game (smoothed, mean over runs)'
set xlabel 'cycle'
set key outside right
plot for [g=1:$games_n] '$out/reward_time.csv' every ::1 using (\$1 == g ? \$2 : NaN):7 with lines lw 2 title sprintf('game %d', g)
EOF
