#!/usr/bin/env python3
"""Summary of scripts/strength.sh's games.csv: mean goal difference with its 95% confidence
interval (Student t), goals, shots, possession, ball thirds, clumps, save rate, stamina."""
import csv
import math
import sys

# Two-sided 95% Student t quantiles by degrees of freedom (normal beyond 30).
T95 = {1: 12.71, 2: 4.30, 3: 3.18, 4: 2.78, 5: 2.57, 6: 2.45, 7: 2.36, 8: 2.31, 9: 2.26,
       10: 2.23, 12: 2.18, 15: 2.13, 20: 2.09, 25: 2.06, 30: 2.04}


def t95(df):
    if df > 30:
        return 1.96
    return T95[max(k for k in T95 if k <= df)]


def mean(xs):
    return sum(xs) / len(xs) if xs else 0.0


def main(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        print("strength: no games")
        return 1
    num = lambda k: [float(r[k]) for r in rows]
    diff = [a - b for a, b in zip(num("goals_for"), num("goals_against"))]
    n = len(diff)
    m = mean(diff)
    half = t95(n - 1) * math.sqrt(sum((d - m) ** 2 for d in diff) / (n - 1) / n) if n > 1 else float("nan")
    on_target_against = sum(num("on_target_against"))
    saves = sum(num("saves"))
    print(f"strength: {n} games {rows[0]['us']} vs {rows[0]['them']}")
    print(f"  goal difference: mean {m:+.2f}, 95% CI [{m - half:+.2f}, {m + half:+.2f}]")
    print(f"  goals: for {sum(num('goals_for')):.0f} (mean {mean(num('goals_for')):.2f}), "
          f"against {sum(num('goals_against')):.0f} (mean {mean(num('goals_against')):.2f}); "
          f"games with a goal for us: {sum(1 for g in num('goals_for') if g > 0)}/{n}")
    print(f"  shots: for {sum(num('shots_for')):.0f} ({sum(num('on_target_for')):.0f} on target), "
          f"against {sum(num('shots_against')):.0f} ({on_target_against:.0f} on target)")
    rate = f"{100 * saves / on_target_against:.0f}%" if on_target_against else "n/a"
    print(f"  goalie: save rate {rate} ({saves:.0f} of {on_target_against:.0f} on target)")
    print(f"  possession {100 * mean(num('possession')):.0f}%; ball in our third "
          f"{100 * mean(num('ball_own_third')):.0f}%, middle {100 * mean(num('ball_mid_third')):.0f}%, "
          f"their third {100 * mean(num('ball_their_third')):.0f}%")
    print(f"  clumps (2 field players < 2 m for > 20 cycles of play on): mean {mean(num('clumps')):.1f} a game")
    print(f"  lowest field-player stamina {min(num('min_stamina')):.0f}; "
          f"player-cycles below the recovery threshold: {sum(num('low_stamina_cycles')):.0f}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
