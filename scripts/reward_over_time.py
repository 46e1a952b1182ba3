#!/usr/bin/env python3
"""The team's reward per possession over game time (thesis figures 4.5-4.9).

    scripts/reward_over_time.py OUT [--bin-cycles N] [--iterations N] [--game-cycles N]

Reads OUT/decisions.csv (train.sh's rows: run,game,cycle,...,reward,...) and writes
OUT/reward_time.csv with one row per game and time bin:

    game,cycle,t,runs,mean_reward,ci95,smoothed

- cycle: the bin's first cycle in its game; t = game - 1 + cycle / game_cycles, the time in
  games since the run's start (the thesis's x axis: the 10 games of a run one after another);
- mean_reward: the bin's reward per possession of each run, averaged over the runs that had a
  rewarded possession in it; ci95: the 95% half-width of that mean (Student's t, runs - 1
  degrees of freedom; 0 with one run);
- smoothed: mean_reward after bi-Laplace smoothing along t, as the thesis draws its curves
  (7 iterations by default). One iteration replaces every inner point by the mean of itself
  and the mean of its two neighbours, y_i <- (y_(i-1) + 2 y_i + y_(i+1)) / 4; the ends stay.

Exit status: 0 on success, 1 when OUT/decisions.csv is missing or malformed (the message names
the file and the line), 2 on bad arguments.
"""
import argparse
import csv
import math
import os
import sys

# Two-sided 95% Student's t for 1..30 degrees of freedom; 1.96 beyond.
T95 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179,
       2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
       2.060, 2.056, 2.052, 2.048, 2.045, 2.042]


def t95(dof):
    return T95[dof - 1] if dof <= len(T95) else 1.96


def bi_laplace(ys, iterations):
    ys = list(ys)
    for _ in range(iterations):
        if len(ys) < 3:
            break
        ys = [ys[0]] + [(ys[i - 1] + 2 * ys[i] + ys[i + 1]) / 4 for i in range(1, len(ys) - 1)] + [ys[-1]]
    return ys


def read_rewards(path, bin_cycles):
    """(game, bin) -> run -> [sum, count] of the rewarded possessions."""
    bins = {}
    with open(path, newline="") as f:
        rows = csv.DictReader(f)
        missing = {"run", "game", "cycle", "reward"} - set(rows.fieldnames or [])
        if missing:
            raise ValueError(f"{path}: no column {', '.join(sorted(missing))}")
        for line, r in enumerate(rows, start=2):
            if r["reward"] == "":
                continue  # an unresolved possession: no reward
            try:
                run, game, cycle, reward = int(r["run"]), int(r["game"]), int(r["cycle"]), float(r["reward"])
            except ValueError:
                raise ValueError(f"{path}:{line}: run, game, cycle and reward must be numbers")
            acc = bins.setdefault((game, cycle // bin_cycles), {}).setdefault(run, [0.0, 0])
            acc[0] += reward
            acc[1] += 1
    return bins


def curve_rows(bins, bin_cycles, game_cycles):
    rows = []
    for (game, b) in sorted(bins):
        means = [s / n for s, n in bins[(game, b)].values()]
        m = sum(means) / len(means)
        ci = 0.0
        if len(means) > 1:
            var = sum((x - m) ** 2 for x in means) / (len(means) - 1)
            ci = t95(len(means) - 1) * math.sqrt(var / len(means))
        cycle = b * bin_cycles
        rows.append([game, cycle, game - 1 + cycle / game_cycles, len(means), m, ci])
    return rows


def main():
    ap = argparse.ArgumentParser(description="reward per possession over game time")
    ap.add_argument("out", help="a train.sh output folder (with decisions.csv)")
    ap.add_argument("--bin-cycles", type=int, default=600, help="cycles per time bin (600: one minute)")
    ap.add_argument("--iterations", type=int, default=7, help="bi-Laplace smoothing iterations")
    ap.add_argument("--game-cycles", type=int, default=6000, help="cycles of a whole game")
    a = ap.parse_args()
    if a.bin_cycles <= 0 or a.game_cycles <= 0 or a.iterations < 0:
        ap.error("--bin-cycles and --game-cycles must be > 0, --iterations >= 0")
    path = os.path.join(a.out, "decisions.csv")
    try:
        rows = curve_rows(read_rewards(path, a.bin_cycles), a.bin_cycles, a.game_cycles)
    except (OSError, ValueError) as e:
        print(f"reward_over_time.py: {e}", file=sys.stderr)
        return 1
    smoothed = bi_laplace([r[4] for r in rows], a.iterations)
    dest = os.path.join(a.out, "reward_time.csv")
    tmp = dest + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["game", "cycle", "t", "runs", "mean_reward", "ci95", "smoothed"])
        for r, s in zip(rows, smoothed):
            w.writerow([r[0], r[1], f"{r[2]:.4f}", r[3], f"{r[4]:.4f}", f"{r[5]:.4f}", f"{s:.4f}"])
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, dest)
    return 0


if __name__ == "__main__":
    sys.exit(main())
