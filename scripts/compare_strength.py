#!/usr/bin/env python3
"""Compares two series of whole games (scripts/strength.sh's games.csv): the goal difference
per game of each (mean, 95% CI), the difference of the means, and the two-sided exact
Mann-Whitney test of "both come from one distribution" (midranks for ties; every split of
the pooled games enumerated up to 300,000 splits, else 200,000 seeded random ones).

    scripts/compare_strength.py A/games.csv B/games.csv [--labels NAME_A NAME_B] [--markdown]
    scripts/compare_strength.py A1.csv B1.csv A2.csv B2.csv ...

With more than one pair (each pair's two series played side by side, on the same seeds):
each pair's difference of the means, their mean, and a two-sided permutation test of it that
shuffles the games within each pair (50,000 seeded draws), so a pair's own conditions (the
machine's load, the binaries, the seeds) cancel.

Exit 0 with the comparison; 1 when a file is missing, empty or malformed (named by file and
line)."""
import argparse
import csv
import itertools
import math
import random
import sys

from strength_summary import t95


def read_gd(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise ValueError(f"{path}: {e.strerror}")
    if not rows:
        raise ValueError(f"{path}: no games")
    out = []
    for line, r in enumerate(rows, start=2):
        try:
            out.append(float(r["goals_for"]) - float(r["goals_against"]))
        except (KeyError, TypeError, ValueError):
            raise ValueError(f"{path}:{line}: goals_for / goals_against missing or not numbers")
    return out


def mean_ci(xs):
    m = sum(xs) / len(xs)
    if len(xs) < 2:
        return m, float("nan")
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1))
    return m, t95(len(xs) - 1) * sd / math.sqrt(len(xs))


def midranks(values):
    order = sorted(range(len(values)), key=lambda i: values[i])
    ranks = [0.0] * len(values)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        for k in range(i, j + 1):
            ranks[order[k]] = (i + j) / 2.0 + 1.0
        i = j + 1
    return ranks


def mann_whitney(a, b, exact_limit=300000, draws=200000):
    """U of a, and the two-sided p of |U - n_a n_b / 2| at least as far out."""
    ranks = midranks(a + b)
    na, nb = len(a), len(b)
    centre = na * nb / 2.0
    u = sum(ranks[:na]) - na * (na + 1) / 2.0
    observed = abs(u - centre) - 1e-9
    if math.comb(na + nb, na) <= exact_limit:
        splits = itertools.combinations(ranks, na)
        total = math.comb(na + nb, na)
    else:
        rng = random.Random(1)
        splits = (rng.sample(ranks, na) for _ in range(draws))
        total = draws
    far = sum(1 for s in splits if abs(sum(s) - na * (na + 1) / 2.0 - centre) >= observed)
    return u, far / total


def pooled_difference(pairs):
    return sum(sum(a) / len(a) - sum(b) / len(b) for a, b in pairs) / len(pairs)


def paired_permutation(pairs, draws=50000):
    """The mean of the pairs' differences (A - B), and its two-sided p with the games shuffled
    within each pair."""
    observed = pooled_difference(pairs)
    rng = random.Random(1)
    far = 0
    for _ in range(draws):
        shuffled = []
        for a, b in pairs:
            games = a + b
            rng.shuffle(games)
            shuffled.append((games[:len(a)], games[len(a):]))
        if abs(pooled_difference(shuffled)) >= abs(observed) - 1e-9:
            far += 1
    return observed, far / draws


def compare_pairs(paths):
    if len(paths) % 2:
        print("compare_strength.py: pairs need an even number of files", file=sys.stderr)
        return 1
    try:
        pairs = [(read_gd(paths[i]), read_gd(paths[i + 1])) for i in range(0, len(paths), 2)]
    except ValueError as e:
        print(f"compare_strength.py: {e}", file=sys.stderr)
        return 1
    for (a, b), i in zip(pairs, range(0, len(paths), 2)):
        print(f"{paths[i]} - {paths[i + 1]}: {sum(a) / len(a) - sum(b) / len(b):+.2f} "
              f"({len(a)} and {len(b)} games)")
    diff, pval = paired_permutation(pairs)
    print(f"difference of the means over {len(pairs)} pairs {diff:+.2f}; permutation within "
          f"each pair, two-sided p = {pval:.3f}")
    return 0


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("a")
    p.add_argument("b")
    p.add_argument("more", nargs="*", help="further pairs: A2 B2 ...")
    p.add_argument("--labels", nargs=2, default=None)
    p.add_argument("--markdown", action="store_true", help="one table row: A | B | difference | p")
    args = p.parse_args(argv)
    if args.more:
        return compare_pairs([args.a, args.b] + args.more)
    la, lb = args.labels or (args.a, args.b)
    try:
        a, b = read_gd(args.a), read_gd(args.b)
    except ValueError as e:
        print(f"compare_strength.py: {e}", file=sys.stderr)
        return 1
    (ma, ha), (mb, hb) = mean_ci(a), mean_ci(b)
    u, pval = mann_whitney(a, b)
    if args.markdown:
        print(f"| {ma:+.2f} +- {ha:.2f} ({len(a)}) | {mb:+.2f} +- {hb:.2f} ({len(b)}) | "
              f"{ma - mb:+.2f} | {pval:.3f} |")
        return 0
    print(f"{la}: {len(a)} games, goal difference {ma:+.2f} +- {ha:.2f} (95% CI)")
    print(f"{lb}: {len(b)} games, goal difference {mb:+.2f} +- {hb:.2f} (95% CI)")
    print(f"difference of the means {ma - mb:+.2f}; Mann-Whitney U = {u:g}, two-sided p = {pval:.3f}"
          f" ({'different' if pval < 0.05 else 'the same within noise'} at 5%)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
